// IndoorAR's lit surface with an emitted colour (exit signs, lamps): the fragment stage behind
// jME's per-pixel Phong vertex stage (Common/MatDefs/Light/Lighting.vert, used as it is, so the
// varyings below are the ones it writes). jME draws a multi-pass material once per light and adds
// the passes; this stage shades the pass's one light with jME's Blinn-Phong library and adds its
// share of the emitted colour (g_EmissiveShare = 1 / passes, set by EmissiveLighting's logic), so
// the sum of the passes holds the emitted colour exactly once, lit by nothing.
#import "Common/ShaderLib/GLSLCompat.glsllib"
#import "Common/ShaderLib/BlinnPhongLighting.glsllib"
#import "Common/ShaderLib/Lighting.glsllib"

// written by the vertex stage
varying vec2 texCoord;
varying vec3 AmbientSum;   // ambient light times the material's ambient (black after the first pass)
varying vec4 DiffuseSum;   // light colour times the material's diffuse; alpha is the material's
varying vec3 SpecularSum;  // light colour times the material's specular
varying vec3 vViewDir;
varying vec4 vLightDir;    // towards the light; w is the distance attenuation
varying vec3 lightVec;
varying vec3 vNormal;

uniform vec4 g_LightDirection;  // a spot light's axis and cone; w is 0 for other lights
uniform float m_Shininess;
uniform float m_AlphaDiscardThreshold;
uniform vec4 m_Emissive;
uniform float g_EmissiveShare;
#ifdef DIFFUSEMAP
uniform sampler2D m_DiffuseMap;
#endif

// The surface's own colour: its texture, or white (the material colours are in the sums).
vec4 surface() {
#ifdef DIFFUSEMAP
    return texture2D(m_DiffuseMap, texCoord);
#else
    return vec4(1.0);
#endif
}

// How much of this pass's light the point takes: (diffuse, specular); none outside a spot's cone.
vec2 reach() {
    float cone = 1.0;
    if (g_LightDirection.w != 0.0) {
        cone = computeSpotFalloff(g_LightDirection, lightVec);
        if (cone <= 0.0) {
            return vec2(0.0);
        }
    }
    return computeLighting(normalize(vNormal), normalize(vViewDir), normalize(vLightDir.xyz),
                           vLightDir.w * cone, m_Shininess);
}

void main() {
    vec4 own = surface();
    float alpha = DiffuseSum.a * own.a;
#ifdef DISCARD_ALPHA
    if (alpha < m_AlphaDiscardThreshold) {
        discard;
    }
#endif
    vec2 k = reach();
    vec3 lit = (AmbientSum + DiffuseSum.rgb * k.x) * own.rgb + SpecularSum * k.y;
    gl_FragColor = vec4(lit + m_Emissive.rgb * g_EmissiveShare, alpha);
}
