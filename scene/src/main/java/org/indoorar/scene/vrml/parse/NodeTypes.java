package org.indoorar.scene.vrml.parse;

import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Map;

/** The 54 built-in VRML97 node types with their fields (ISO/IEC 14772-1:1997, section 6). */
final class NodeTypes {

    private NodeTypes() {
    }

    private static final String BBOX = "SFVec3f bboxCenter; SFVec3f bboxSize; ";
    private static final String GROUP_EVENTS = "in MFNode addChildren; in MFNode removeChildren";
    private static final String BIND_EVENTS = "in SFBool set_bind; out SFBool isBound; out SFTime bindTime";
    private static final String INTERP = "MFFloat key; %s keyValue; in SFFloat set_fraction; out %s value_changed";

    private static final String[][] SPECS = {
        {"Anchor", "MFNode children; SFString description; MFString parameter; MFString url; " + BBOX + GROUP_EVENTS},
        {"Appearance", "SFNode material; SFNode texture; SFNode textureTransform"},
        {"AudioClip", "SFString description; SFBool loop; SFFloat pitch; SFTime startTime; SFTime stopTime; "
                + "MFString url; out SFTime duration_changed; out SFBool isActive"},
        {"Background", "MFFloat groundAngle; MFColor groundColor; MFString backUrl; MFString bottomUrl; "
                + "MFString frontUrl; MFString leftUrl; MFString rightUrl; MFString topUrl; MFFloat skyAngle; "
                + "MFColor skyColor; " + BIND_EVENTS},
        {"Billboard", "SFVec3f axisOfRotation; MFNode children; " + BBOX + GROUP_EVENTS},
        {"Box", "SFVec3f size"},
        {"Collision", "MFNode children; SFBool collide; " + BBOX + "SFNode proxy; out SFTime collideTime; "
                + GROUP_EVENTS},
        {"Color", "MFColor color"},
        {"ColorInterpolator", String.format(INTERP, "MFColor", "SFColor")},
        {"Cone", "SFFloat bottomRadius; SFFloat height; SFBool side; SFBool bottom"},
        {"Coordinate", "MFVec3f point"},
        {"CoordinateInterpolator", String.format(INTERP, "MFVec3f", "MFVec3f")},
        {"Cylinder", "SFBool bottom; SFFloat height; SFFloat radius; SFBool side; SFBool top"},
        {"CylinderSensor", "SFBool autoOffset; SFFloat diskAngle; SFBool enabled; SFFloat maxAngle; "
                + "SFFloat minAngle; SFFloat offset; out SFBool isActive; out SFRotation rotation_changed; "
                + "out SFVec3f trackPoint_changed"},
        {"DirectionalLight", "SFFloat ambientIntensity; SFColor color; SFVec3f direction; SFFloat intensity; "
                + "SFBool on"},
        {"ElevationGrid", "in MFFloat set_height; SFNode color; SFNode normal; SFNode texCoord; MFFloat height; "
                + "SFBool ccw; SFBool colorPerVertex; SFFloat creaseAngle; SFBool normalPerVertex; SFBool solid; "
                + "SFInt32 xDimension; SFFloat xSpacing; SFInt32 zDimension; SFFloat zSpacing"},
        {"Extrusion", "in MFVec2f set_crossSection; in MFRotation set_orientation; in MFVec2f set_scale; "
                + "in MFVec3f set_spine; SFBool beginCap; SFBool ccw; SFBool convex; SFFloat creaseAngle; "
                + "MFVec2f crossSection; SFBool endCap; MFRotation orientation; MFVec2f scale; SFBool solid; "
                + "MFVec3f spine"},
        {"Fog", "SFColor color; SFString fogType; SFFloat visibilityRange; " + BIND_EVENTS},
        {"FontStyle", "MFString family; SFBool horizontal; MFString justify; SFString language; "
                + "SFBool leftToRight; SFFloat size; SFFloat spacing; SFString style; SFBool topToBottom"},
        {"Group", "MFNode children; " + BBOX + GROUP_EVENTS},
        {"ImageTexture", "MFString url; SFBool repeatS; SFBool repeatT"},
        {"IndexedFaceSet", "in MFInt32 set_colorIndex; in MFInt32 set_coordIndex; in MFInt32 set_normalIndex; "
                + "in MFInt32 set_texCoordIndex; SFNode color; SFNode coord; SFNode normal; SFNode texCoord; "
                + "SFBool ccw; MFInt32 colorIndex; SFBool colorPerVertex; SFBool convex; MFInt32 coordIndex; "
                + "SFFloat creaseAngle; MFInt32 normalIndex; SFBool normalPerVertex; SFBool solid; "
                + "MFInt32 texCoordIndex"},
        {"IndexedLineSet", "in MFInt32 set_colorIndex; in MFInt32 set_coordIndex; SFNode color; SFNode coord; "
                + "MFInt32 colorIndex; SFBool colorPerVertex; MFInt32 coordIndex"},
        {"Inline", "MFString url; " + BBOX.trim().replaceAll(";$", "")},
        {"LOD", "MFNode level; SFVec3f center; MFFloat range"},
        {"Material", "SFFloat ambientIntensity; SFColor diffuseColor; SFColor emissiveColor; SFFloat shininess; "
                + "SFColor specularColor; SFFloat transparency"},
        {"MovieTexture", "SFBool loop; SFFloat speed; SFTime startTime; SFTime stopTime; MFString url; "
                + "SFBool repeatS; SFBool repeatT; out SFTime duration_changed; out SFBool isActive"},
        {"NavigationInfo", "MFFloat avatarSize; SFBool headlight; SFFloat speed; MFString type; "
                + "SFFloat visibilityLimit; " + BIND_EVENTS},
        {"Normal", "MFVec3f vector"},
        {"NormalInterpolator", String.format(INTERP, "MFVec3f", "MFVec3f")},
        {"OrientationInterpolator", String.format(INTERP, "MFRotation", "SFRotation")},
        {"PixelTexture", "SFImage image; SFBool repeatS; SFBool repeatT"},
        {"PlaneSensor", "SFBool autoOffset; SFBool enabled; SFVec2f maxPosition; SFVec2f minPosition; "
                + "SFVec3f offset; out SFBool isActive; out SFVec3f trackPoint_changed; "
                + "out SFVec3f translation_changed"},
        {"PointLight", "SFFloat ambientIntensity; SFVec3f attenuation; SFColor color; SFFloat intensity; "
                + "SFVec3f location; SFBool on; SFFloat radius"},
        {"PointSet", "SFNode color; SFNode coord"},
        {"PositionInterpolator", String.format(INTERP, "MFVec3f", "SFVec3f")},
        {"ProximitySensor", "SFVec3f center; SFVec3f size; SFBool enabled; out SFBool isActive; "
                + "out SFVec3f position_changed; out SFRotation orientation_changed; out SFTime enterTime; "
                + "out SFTime exitTime"},
        {"ScalarInterpolator", String.format(INTERP, "MFFloat", "SFFloat")},
        {"Script", "MFString url; SFBool directOutput; SFBool mustEvaluate"},
        {"Shape", "SFNode appearance; SFNode geometry"},
        {"Sound", "SFVec3f direction; SFFloat intensity; SFVec3f location; SFFloat maxBack; SFFloat maxFront; "
                + "SFFloat minBack; SFFloat minFront; SFFloat priority; SFNode source; SFBool spatialize"},
        {"Sphere", "SFFloat radius"},
        {"SphereSensor", "SFBool autoOffset; SFBool enabled; SFRotation offset; out SFBool isActive; "
                + "out SFRotation rotation_changed; out SFVec3f trackPoint_changed"},
        {"SpotLight", "SFFloat ambientIntensity; SFVec3f attenuation; SFFloat beamWidth; SFColor color; "
                + "SFFloat cutOffAngle; SFVec3f direction; SFFloat intensity; SFVec3f location; SFBool on; "
                + "SFFloat radius"},
        {"Switch", "MFNode choice; SFInt32 whichChoice"},
        {"Text", "MFString string; SFNode fontStyle; MFFloat length; SFFloat maxExtent"},
        {"TextureCoordinate", "MFVec2f point"},
        {"TextureTransform", "SFVec2f center; SFFloat rotation; SFVec2f scale; SFVec2f translation"},
        {"TimeSensor", "SFTime cycleInterval; SFBool enabled; SFBool loop; SFTime startTime; SFTime stopTime; "
                + "out SFTime cycleTime; out SFFloat fraction_changed; out SFBool isActive; out SFTime time"},
        {"TouchSensor", "SFBool enabled; out SFVec3f hitNormal_changed; out SFVec3f hitPoint_changed; "
                + "out SFVec2f hitTexCoord_changed; out SFBool isActive; out SFBool isOver; out SFTime touchTime"},
        {"Transform", "SFVec3f center; MFNode children; SFRotation rotation; SFVec3f scale; "
                + "SFRotation scaleOrientation; SFVec3f translation; " + BBOX + GROUP_EVENTS},
        {"Viewpoint", "SFFloat fieldOfView; SFBool jump; SFRotation orientation; SFVec3f position; "
                + "SFString description; " + BIND_EVENTS},
        {"VisibilitySensor", "SFVec3f center; SFBool enabled; SFVec3f size; out SFTime enterTime; "
                + "out SFTime exitTime; out SFBool isActive"},
        {"WorldInfo", "MFString info; SFString title"},
    };

    private static final Map<String, NodeType> BUILT_IN = new HashMap<>();

    static {
        for (String[] spec : SPECS) {
            Map<String, FieldType> fields = new LinkedHashMap<>();
            Map<String, FieldType> events = new LinkedHashMap<>();
            for (String decl : spec[1].split(";")) {
                String[] w = decl.trim().split("\\s+");
                if (w.length == 3) {
                    events.put(w[2], FieldType.valueOf(w[1]));
                } else if (w.length == 2) {
                    fields.put(w[1], FieldType.valueOf(w[0]));
                } else {
                    throw new IllegalStateException("bad spec " + spec[0] + ": " + decl);
                }
            }
            // Every exposedField also has set_X and X_changed events; ROUTEs may name either.
            BUILT_IN.put(spec[0], new NodeType(spec[0], fields, events));
        }
    }

    /** The built-in type, or null. */
    static NodeType builtIn(String name) {
        return BUILT_IN.get(name);
    }
}
