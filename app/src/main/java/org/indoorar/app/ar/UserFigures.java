package org.indoorar.app.ar;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.asset.AssetManager;
import com.jme3.font.BitmapText;
import com.jme3.material.Material;
import com.jme3.math.ColorRGBA;
import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.shape.Box;
import com.jme3.scene.shape.Cylinder;
import com.jme3.scene.shape.Sphere;

import org.indoorar.common.geom.Pose;
import org.indoorar.scene.aug.CaptionControl;
import org.indoorar.scene.aug.Captions;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.graph.SceneGraph;

/**
 * The other users as standing figures in the augmentation branch, each with its name in a caption
 * facing the viewer: a body (cylinder) and a head (sphere) 1.7 m tall, with a nose showing where the
 * user looks. A user's position is their camera, so the figure's eyes are there (the feet 1.6 m below).
 *
 * <p>{@link #set} may be called from any thread; the figures change on the render thread in the
 * next {@link #update}. Each update also hands this application's camera pose (T_WC, world) to the
 * camera listener (what the window publishes for the others).
 */
public final class UserFigures extends BaseAppState {

    /** How tall a figure stands, metres. */
    public static final float HEIGHT = 1.7f;
    /** How far below the user's camera (their eyes) the feet are, metres. */
    public static final float EYE_HEIGHT = 1.6f;
    /** Name of a figure's node: this prefix and the user's key. */
    public static final String NODE_PREFIX = "user:";

    private static final ColorRGBA BODY = new ColorRGBA(0.95f, 0.45f, 0.05f, 1f);
    private static final ColorRGBA CAPTION = new ColorRGBA(1f, 0.6f, 0.15f, 1f);

    private final SceneGraph graph;
    private final JmeSiteFrame site;
    private final Consumer<Pose> cameraListener;
    private final Node root = new Node("other-users");
    private final Map<String, Node> figures = new HashMap<>();
    private final AtomicReference<List<UserFigure>> pending = new AtomicReference<>();
    private AssetManager assets;
    private Camera cam;
    private Material body;

    /**
     * @param graph          the scene's graph (the figures go in its augmentation)
     * @param site           its site frame
     * @param cameraListener given this application's camera pose every frame (null for none)
     */
    public UserFigures(SceneGraph graph, JmeSiteFrame site, Consumer<Pose> cameraListener) {
        this.graph = Objects.requireNonNull(graph, "graph");
        this.site = Objects.requireNonNull(site, "site");
        this.cameraListener = cameraListener;
    }

    /** The users to show, replacing those shown; any thread (applied on the render thread). */
    public void set(List<UserFigure> users) {
        pending.set(users == null ? List.of() : List.copyOf(users));
    }

    /** The node holding the figures (render thread). */
    public Node root() {
        return root;
    }

    /** The figure of a user's key, or null (render thread). */
    public Node figure(String key) {
        return figures.get(key);
    }

    @Override
    protected void initialize(Application app) {
        assets = app.getAssetManager();
        cam = app.getCamera();
        body = org.indoorar.scene.aug.Shapes3D.shaded(assets, BODY);
    }

    @Override
    protected void cleanup(Application app) {
        root.detachAllChildren();
        figures.clear();
    }

    @Override
    protected void onEnable() {
        graph.addAugmentation(root);
    }

    @Override
    protected void onDisable() {
        graph.removeAugmentation(root);
    }

    @Override
    public void update(float tpf) {
        List<UserFigure> users = pending.getAndSet(null);
        if (users != null) {
            apply(users);
        }
        if (cameraListener != null) {
            cameraListener.accept(CameraConversion.poseOf(cam, site));
        }
    }

    private void apply(List<UserFigure> users) {
        Map<String, UserFigure> wanted = new HashMap<>();
        for (UserFigure u : users) {
            if (u.world().isFinite()) {
                wanted.put(u.key(), u);
            }
        }
        figures.entrySet().removeIf(e -> {
            if (!wanted.containsKey(e.getKey())) {
                e.getValue().removeFromParent();
                return true;
            }
            return false;
        });
        boolean added = false;
        for (UserFigure u : wanted.values()) {
            Node f = figures.get(u.key());
            if (f == null || !u.name().equals(f.getUserData("indoorar:userName"))) {
                if (f != null) {
                    f.removeFromParent();
                }
                f = build(u);
                figures.put(u.key(), f);
                root.attachChild(f);
                added = true;
            }
            f.setLocalTranslation(site.worldToJme(u.world()));
            f.setLocalRotation(facing(u.headingDeg()));
        }
        if (added && isEnabled()) {
            graph.addAugmentation(root); // styles the new figures as the branch is styled
        }
    }

    /** The rotation about jME's up axis that turns a figure's front (-z, north) to a heading (clockwise from north). */
    static Quaternion facing(double headingDeg) {
        float a = Double.isFinite(headingDeg) ? (float) Math.toRadians(headingDeg) : 0f;
        return new Quaternion().fromAngleAxis(-a, Vector3f.UNIT_Y);
    }

    private Node build(UserFigure u) {
        Node f = new Node(NODE_PREFIX + u.key());
        f.setUserData("indoorar:userName", u.name());
        Quaternion upright = new Quaternion().fromAngleAxis(-FastMath.HALF_PI, Vector3f.UNIT_X); // cylinder axis z -> y
        float headR = 0.12f;
        float bodyLen = HEIGHT - 2 * headR - 0.02f;
        Geometry trunk = org.indoorar.scene.aug.Shapes3D.geometry("body", new Cylinder(2, 16, 0.2f, bodyLen, true), body);
        trunk.setLocalRotation(upright);
        trunk.setLocalTranslation(0, -EYE_HEIGHT + bodyLen / 2, 0);
        Geometry head = org.indoorar.scene.aug.Shapes3D.geometry("head", new Sphere(12, 16, headR), body);
        float headY = -EYE_HEIGHT + HEIGHT - headR;
        head.setLocalTranslation(0, headY, 0);
        Geometry nose = org.indoorar.scene.aug.Shapes3D.geometry("nose", new Box(0.03f, 0.03f, 0.06f), body);
        nose.setLocalTranslation(0, headY, -headR - 0.04f);
        f.attachChild(trunk);
        f.attachChild(head);
        f.attachChild(nose);
        float minPx = CaptionControl.thesisMinimumPixels(cam.getHeight());
        Node caption = Captions.create(assets, u.name(), CAPTION, new Vector3f(0, headY + headR + 0.2f, 0), 0.15f, cam,
                minPx, null);
        caption.setName("user-caption");
        f.attachChild(caption);
        return f;
    }

    /** The text of a figure's caption (render thread; tests). */
    static String captionText(Spatial figure) {
        Spatial c = ((Node) figure).getChild("user-caption");
        BitmapText[] found = new BitmapText[1];
        c.depthFirstTraversal(s -> {
            if (s instanceof BitmapText t) {
                found[0] = t;
            }
        });
        return found[0] == null ? null : found[0].getText();
    }
}
