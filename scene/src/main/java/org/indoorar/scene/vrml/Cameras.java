package org.indoorar.scene.vrml;

import java.util.LinkedHashMap;
import java.util.Map;
import org.indoorar.common.geom.SiteFrame;
import org.indoorar.gltf.Camera;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.scene.vrml.WalkedScene.ViewpointUse;
import org.indoorar.scene.vrml.geometry.Transforms;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Matrix4d;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * A Viewpoint as a perspective glTF camera on the node pass 1 placed for it (see
 * {@link VrmlToGltf}): the node's translation is the Viewpoint's position, its rotation the
 * Viewpoint's orientation, both through the enclosing transforms; the clipping planes come from
 * the bound NavigationInfo.
 */
final class Cameras {

    private Cameras() {
    }

    static void write(ViewpointUse use, VrmlNode navigationInfo, GltfBuilder gltf, SiteFrame site,
                      Warnings warnings) throws VrmlException {
        VrmlNode n = use.viewpoint();
        Matrix4d m = use.m();
        double[] p = n.vec("position", 0, 0, 10);
        Vector3d pos = m.transformPosition(new Vector3d(p[0], p[1], p[2]));
        Quaterniond q = new Quaterniond();
        m.getNormalizedRotation(q);
        q.mul(Transforms.axisAngle(n.vec("orientation", 0, 0, 1, 0))).normalize();
        double fov = n.number("fieldOfView", VrmlToGltf.DEFAULT_FIELD_OF_VIEW);
        if (!(fov > 0 && fov < Math.PI)) {
            warnings.add(n.pos(), "Viewpoint.fieldOfView " + fov + " is not in (0, pi): "
                    + VrmlToGltf.DEFAULT_FIELD_OF_VIEW + " is used");
            fov = VrmlToGltf.DEFAULT_FIELD_OF_VIEW;
        }
        double scale = Math.cbrt(Math.abs(m.determinant3x3()));
        if (!(scale > 0 && Double.isFinite(scale))) {
            scale = 1;
        }
        double znear = VrmlToGltf.DEFAULT_ZNEAR;
        double zfar = 0;
        if (navigationInfo != null) {
            double[] avatar = navigationInfo.doubles("avatarSize");
            if (avatar.length > 0 && avatar[0] > 0) {
                znear = avatar[0] / 2 * scale;
            }
            double visibility = navigationInfo.number("visibilityLimit", 0);
            if (visibility > 0) {
                zfar = visibility * scale;
                if ((float) zfar <= (float) znear) {
                    warnings.add(navigationInfo.pos(), "NavigationInfo.visibilityLimit " + visibility
                            + " is not beyond the near plane " + znear + ": the cameras have no far plane");
                    zfar = 0;
                }
            }
        }
        TreeNode t = use.node();
        if (!Float.isFinite((float) znear) || !Float.isFinite((float) zfar)) {
            throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), "Viewpoint: clipping planes "
                    + znear + " .. " + zfar + " are out of the range of a float");
        }
        Camera camera;
        try {
            camera = new Camera(t.name, (float) fov, (float) znear, (float) zfar, 0);
        } catch (IllegalArgumentException e) {
            // clipping planes scaled past what a float holds (or to zero)
            throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), "Viewpoint: " + e.getMessage());
        }
        t.camera = gltf.addCamera(camera);
        t.translation = ModelFrame.toGltf(site, pos);
        if (q.x != 0 || q.y != 0 || q.z != 0) {
            t.rotation = new double[] {q.x, q.y, q.z, q.w};
        }
        Map<String, Object> vp = new LinkedHashMap<>();
        vp.put("description", n.string("description", ""));
        vp.put("fieldOfView", n.number("fieldOfView", VrmlToGltf.DEFAULT_FIELD_OF_VIEW));
        vp.put("jump", n.bool("jump", true));
        t.extras = Map.of("indoorar:viewpoint", vp);
    }
}
