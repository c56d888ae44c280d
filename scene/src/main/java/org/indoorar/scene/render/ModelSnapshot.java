package org.indoorar.scene.render;

import com.jme3.bounding.BoundingBox;
import com.jme3.bounding.BoundingVolume;
import com.jme3.math.ColorRGBA;
import com.jme3.math.FastMath;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gltf.GlbFile;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.aug.BuildingNames;
import org.indoorar.scene.aug.CaptionControl;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.LoadedModel;
import org.indoorar.scene.graph.ModelViewpoint;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.place.Placement;

/**
 * Renders a .glb offscreen from a viewpoint to an image: to look at converted models and GIS
 * scenes. The scene's site frame is the model's own origin.
 */
public final class ModelSnapshot {

    private ModelSnapshot() {
    }

    /**
     * Renders {@code glb} as {@code req} says.
     *
     * @throws IOException            when the model cannot be read (the message names the file)
     * @throws GlUnavailableException when no OpenGL context can be created
     */
    public static BufferedImage render(Path glb, SnapshotRequest req) throws IOException, GlUnavailableException {
        GlbFile summary = GlbFile.read(glb);
        JmeSiteFrame site = siteFrame(summary, Placement.load(glb));
        try (OffscreenRenderer r = OffscreenRenderer.start(req.width(), req.height(), 0)) {
            IOException[] failure = {null};
            r.run(() -> {
                try {
                    SceneGraph scene = new SceneGraph(site, r.app().getAssetManager());
                    LoadedModel model = scene.load(new GlbLoader(r.app().getAssetManager()), glb);
                    scene.setStyle(Branch.MODEL, req.style());
                    scene.update(0);
                    SceneViewState view = new SceneViewState(scene, false);
                    view.setBackground(new ColorRGBA(0.85f, 0.88f, 0.92f, 1));
                    r.app().getStateManager().attach(view);
                    if (req.viewpoint() != null) {
                        fromViewpoint(r.app().getCamera(), scene, model, req);
                    } else {
                        aim(r.app().getCamera(), scene, site, req);
                    }
                    if (req.buildingNames()) {
                        new BuildingNames(scene, r.app().getAssetManager(), r.app().getCamera(), 3f,
                                CaptionControl.thesisMinimumPixels(req.height())).setShown(true);
                        scene.update(0);
                    }
                } catch (IOException e) {
                    failure[0] = e;
                }
            });
            if (failure[0] != null) {
                throw failure[0];
            }
            r.capture(); // let the states initialise and the first frame settle
            return r.capture();
        }
    }

    /**
     * The site frame the picture is rendered in: the model's own origin, or, for a model placed in
     * the world ({@code model place}), the world point where the placement puts the centre of its
     * bounds. jME holds coordinates relative to this point in floats, so it must be near the model:
     * a model in its own small frame placed at Montreal coordinates has an origin at the world's
     * origin, 5,000 km away, where a float steps by half a metre.
     */
    static JmeSiteFrame siteFrame(GlbFile summary, Placement placement) {
        if (placement == null) {
            return JmeSiteFrame.of(summary.origin());
        }
        double[] c = {0, 0, 0};
        if (summary.min() != null && summary.max() != null) {
            for (int k = 0; k < 3; k++) {
                c[k] = (summary.min()[k] + summary.max()[k]) / 2;
            }
        }
        // glTF point c is the model-frame point c + origin (glTF axes: E0, H0, -N0), as SceneGraph places it.
        org.indoorar.gltf.Origin o = summary.origin();
        double[] w = placement.toWorld(c[0] + o.easting(), c[1] + o.height(), c[2] - o.northing());
        return JmeSiteFrame.at(new Vec3(w[0], w[1], w[2]));
    }

    private static void fromViewpoint(Camera cam, SceneGraph scene, LoadedModel model, SnapshotRequest req)
            throws IOException {
        ModelViewpoint v = model.viewpoints().stream().filter(x -> x.name().equals(req.viewpoint())).findFirst()
                .orElseThrow(() -> new IOException(model.file() + ": no viewpoint named '" + req.viewpoint() + "'"
                        + (model.viewpoints().isEmpty() ? " (the model has none)" : "; it has "
                        + model.viewpoints().stream().map(ModelViewpoint::name).distinct().toList())));
        scene.update(0);
        BoundingVolume bv = scene.model().getWorldBound();
        float far = 1000;
        if (bv instanceof BoundingBox b) {
            far = Math.max(100, b.distanceToEdge(v.location()) + 4 * b.getExtent(null).length());
        }
        float fov = Float.isNaN(v.yfov()) ? (float) req.fovYDegrees() : (float) Math.toDegrees(v.yfov());
        cam.setFrustumPerspective(fov, req.width() / (float) req.height(), 0.05f, far);
        cam.setLocation(v.location());
        cam.setRotation(v.rotation());
    }

    private static void aim(Camera cam, SceneGraph scene, JmeSiteFrame site, SnapshotRequest req) {
        BoundingVolume bv = scene.model().getWorldBound();
        Vector3f centre = bv != null ? bv.getCenter().clone() : new Vector3f();
        float radius = 1;
        if (bv instanceof BoundingBox b) {
            radius = Math.max(0.5f, new Vector3f(b.getXExtent(), b.getYExtent(), b.getZExtent()).length());
        }
        Vector3f target = req.lookAt() != null ? site.worldToJme(req.lookAt()) : centre;
        Vector3f eye;
        if (req.eye() != null) {
            eye = site.worldToJme(req.eye());
        } else {
            float dist = radius / FastMath.sin((float) Math.toRadians(req.fovYDegrees()) / 2) * 1.05f;
            eye = target.add(new Vector3f(-1, 0.8f, 1).normalizeLocal().multLocal(dist)); // south-west, above
        }
        float dist = Math.max(eye.distance(target), 0.01f);
        cam.setFrustumPerspective((float) req.fovYDegrees(), req.width() / (float) req.height(),
                Math.max(0.01f, dist / 1000), Math.max(100, dist + 4 * radius));
        cam.setLocation(eye);
        Vector3f dir = target.subtract(eye);
        if (dir.lengthSquared() < 1e-10f) {
            dir.set(0, 0, -1);
        }
        Vector3f up = Math.abs(dir.normalize().y) > 0.999f ? Vector3f.UNIT_Z.negate() : Vector3f.UNIT_Y;
        cam.lookAtDirection(dir.normalizeLocal(), up);
    }

    /** The world point the default framing looks at (the model's bounds centre), for messages. */
    public static Vec3 centreOf(GlbFile g) {
        if (g.min() == null) {
            return new Vec3(g.origin().easting(), g.origin().northing(), g.origin().height());
        }
        double[] a = g.min();
        double[] b = g.max();
        return JmeSiteFrame.of(g.origin()).jmeToWorld((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
    }

    /** Writes a PNG through a temporary file in the same folder, so a failure never leaves half a file. */
    public static void writePng(BufferedImage img, Path out) throws IOException {
        org.indoorar.common.io.AtomicFiles.write(out, tmp -> {
            if (!ImageIO.write(img, "png", tmp.toFile())) {
                throw new IOException("no PNG writer available");
            }
        });
    }
}
