// The per-pixel path of jME's Common/MatDefs/Light/Lighting.frag (jME 3.8; BSD licence) for what
// IndoorAR's .glb reader sets (material colours, a diffuse map, vertex colours, alpha discard), plus
// the emitted colour. jME draws one pass per light and adds them up; each pass adds its share of the
// emitted colour (g_EmissiveShare, 1 / passes, set by EmissiveLightingLogic), so the sum holds it once.
#import "Common/ShaderLib/GLSLCompat.glsllib"
#import "Common/ShaderLib/BlinnPhongLighting.glsllib"
#import "Common/ShaderLib/Lighting.glsllib"

varying vec2 texCoord;

varying vec3 AmbientSum;
varying vec4 DiffuseSum;
varying vec3 SpecularSum;

uniform vec4 g_LightDirection;
varying vec3 vViewDir;
varying vec4 vLightDir;
varying vec3 lightVec;
varying vec3 vNormal;

#ifdef DIFFUSEMAP
  uniform sampler2D m_DiffuseMap;
#endif

uniform float m_AlphaDiscardThreshold;
uniform float m_Shininess;
uniform vec4 m_Emissive;
uniform float g_EmissiveShare;

void main(){
    #ifdef DIFFUSEMAP
      vec4 diffuseColor = texture2D(m_DiffuseMap, texCoord);
    #else
      vec4 diffuseColor = vec4(1.0);
    #endif

    float alpha = DiffuseSum.a * diffuseColor.a;
    #ifdef DISCARD_ALPHA
        if(alpha < m_AlphaDiscardThreshold){
            discard;
        }
    #endif

    vec3 emitted = m_Emissive.rgb * g_EmissiveShare;
    vec3 normal = normalize(vNormal);
    vec4 lightDir = vLightDir;
    lightDir.xyz = normalize(lightDir.xyz);
    vec3 viewDir = normalize(vViewDir);
    float spotFallOff = 1.0;
    if(g_LightDirection.w != 0.0){
        spotFallOff = computeSpotFalloff(g_LightDirection, lightVec);
        if(spotFallOff <= 0.0){
            gl_FragColor.rgb = AmbientSum * diffuseColor.rgb + emitted;
            gl_FragColor.a = alpha;
            return;
        }
    }

    vec2 light = computeLighting(normal, viewDir, lightDir.xyz, lightDir.w * spotFallOff, m_Shininess);
    gl_FragColor.rgb = AmbientSum * diffuseColor.rgb
                     + DiffuseSum.rgb * diffuseColor.rgb * vec3(light.x)
                     + SpecularSum * vec3(light.y)
                     + emitted;
    gl_FragColor.a = alpha;
}
