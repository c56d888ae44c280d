package org.indoorar.scene.vrml;

import org.indoorar.common.geom.SiteFrame;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Light;
import org.indoorar.scene.vrml.WalkedScene.LightUse;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Matrix4d;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * VRML's DirectionalLight, PointLight and SpotLight as KHR_lights_punctual lights, each on its
 * own node placed (and, but for a point light, turned) by the use's transform. A light that is
 * off is left out.
 */
final class Lights {

    private Lights() {
    }

    static void write(LightUse use, GltfBuilder gltf, SiteFrame site, Warnings warnings) throws VrmlException {
        VrmlNode n = use.light();
        if (!n.bool("on", true)) {
            warnings.add(n.pos(), n.typeName() + " is off: not converted");
            return;
        }
        double[] c = n.vec("color", 1, 1, 1);
        float intensity = toFloat(n, "intensity", n.number("intensity", 1));
        Light.Type type = switch (n.typeName()) {
            case "DirectionalLight" -> Light.Type.DIRECTIONAL;
            case "PointLight" -> Light.Type.POINT;
            default -> Light.Type.SPOT;
        };
        float range = type == Light.Type.DIRECTIONAL ? 0 : toFloat(n, "radius", n.number("radius", 100));
        float outer = (float) Math.min(Math.PI / 2, n.number("cutOffAngle", 0.785398));
        float inner = (float) Math.min(outer * 0.999, n.number("beamWidth", 1.570796));
        int l = gltf.addLight(new Light(n.defName(), type, new float[] {toFloat(n, "color", c[0]),
                toFloat(n, "color", c[1]), toFloat(n, "color", c[2])},
                intensity, range, inner, outer));
        TreeNode t = new TreeNode(n.defName(), n.pos());
        t.light = l;
        Matrix4d m = use.m();
        if (type != Light.Type.POINT) {
            double[] d = n.vec("direction", 0, 0, -1);
            Vector3d dir = m.transformDirection(new Vector3d(d[0], d[1], d[2]));
            if (dir.lengthSquared() > 0) {
                dir.normalize();
                Quaterniond q = new Quaterniond().rotationTo(0, 0, -1, dir.x, dir.y, dir.z);
                t.rotation = new double[] {q.x, q.y, q.z, q.w};
            }
        }
        if (type != Light.Type.DIRECTIONAL) {
            double[] p = n.vec("location", 0, 0, 0);
            Vector3d v = m.transformPosition(new Vector3d(p[0], p[1], p[2]));
            t.translation = ModelFrame.toGltf(site, v);
        }
        use.parent().children.add(t);
    }

    /** A field's value as a float; one past a float's range cannot be written. */
    private static float toFloat(VrmlNode n, String field, double v) throws VrmlException {
        float f = (float) v;
        if (!Float.isFinite(f)) {
            throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), n.typeName() + "." + field + " "
                    + v + " is out of the range of a float");
        }
        return f;
    }
}
