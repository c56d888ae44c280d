package org.indoorar.scene.graph;

import com.jme3.asset.AssetManager;
import com.jme3.light.AmbientLight;
import com.jme3.light.DirectionalLight;
import com.jme3.light.Light;
import com.jme3.math.ColorRGBA;
import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gltf.Origin;
import org.indoorar.scene.place.Placement;

/**
 * The scene graph of the thesis (Figure 3.4): two separate root nodes, the virtual model and
 * the augmentation, both in jME coordinates of one {@link JmeSiteFrame}. They are separate roots (not
 * children of one node) so a renderer can draw the augmentation in its own pass on top of the
 * model (AR mode) or depth-tested with it (VR mode), and hiding the model never hides the
 * augmentation.
 *
 * <p>Each branch has a {@link DisplayStyle}; models added later take their branch's style. The
 * scene's default lights (an ambient, a sun and a fill) are on the model root and on the augmentation
 * root and switch with {@link #setLightsOn}.
 *
 * <p>Threading: build and change a detached SceneGraph on any one thread; once its roots are
 * attached to a viewport, change it only on the render thread ({@code app.enqueue}): its changing
 * methods then throw an {@link IllegalThreadStateException} on another thread
 * ({@link RenderThreadWarden}). Loading the .glb ({@link GlbLoader#load}) may happen on a worker;
 * {@link #addModel} then on the render thread.
 */
public final class SceneGraph {

    private final JmeSiteFrame site;
    private final BranchStyler styler;
    private final Map<Branch, Node> roots = new EnumMap<>(Branch.class);
    private final Map<Branch, DisplayStyle> styles = new EnumMap<>(Branch.class);
    private final List<Light> lights = new ArrayList<>();
    private final List<LoadedModel> models = new ArrayList<>();
    private boolean lightsOn = true;

    /**
     * @param site   the site frame every branch renders in
     * @param assets asset manager (materials for display styles)
     */
    public SceneGraph(JmeSiteFrame site, AssetManager assets) {
        this.site = Objects.requireNonNull(site, "site");
        this.styler = new BranchStyler(assets);
        roots.put(Branch.MODEL, new Node("virtual-model"));
        roots.put(Branch.AUGMENTATION, new Node("augmentation"));
        styles.put(Branch.MODEL, DisplayStyle.DEFAULT);
        styles.put(Branch.AUGMENTATION, DisplayStyle.DEFAULT);
        // An ambient for the faces no light reaches, a sun from the south-west, above, and a weaker
        // fill from the north-east so walls facing away from the sun are still modelled.
        lights.add(new AmbientLight(ColorRGBA.White.mult(0.4f)));
        lights.add(new DirectionalLight(new Vector3f(0.4f, -1f, -0.3f).normalizeLocal(), ColorRGBA.White.mult(0.9f)));
        lights.add(new DirectionalLight(new Vector3f(-0.5f, -0.4f, 0.6f).normalizeLocal(), ColorRGBA.White.mult(0.35f)));
        for (Node n : roots.values()) {
            lights.forEach(n::addLight);
        }
    }

    /** The site frame of the scene. */
    public JmeSiteFrame site() {
        return site;
    }

    /** The root node of a branch. */
    public Node root(Branch b) {
        return roots.get(b);
    }

    /** The virtual model's root. */
    public Node model() {
        return roots.get(Branch.MODEL);
    }

    /** The augmentation's root. */
    public Node augmentation() {
        return roots.get(Branch.AUGMENTATION);
    }

    /** The models added so far. */
    public List<LoadedModel> models() {
        return List.copyOf(models);
    }

    /**
     * Loads a .glb and adds it to the model branch, placed in the site frame: its glTF
     * coordinates are relative to its {@code indoorar:origin}, or, when a placement is stored beside
     * it (the CAD placement of the converter), in the model frame of that placement.
     */
    public LoadedModel load(GlbLoader loader, Path file) throws IOException {
        LoadedModel m = loader.load(file);
        Placement placement = Placement.load(file);
        addModel(m, placement);
        return m;
    }

    /** Adds a loaded model to the model branch, with an optional CAD placement (null for none). */
    public void addModel(LoadedModel m, Placement placement) {
        RenderThreadWarden.check(model());
        Spatial s = m.spatial();
        Origin o = m.origin();
        if (placement == null) {
            // glTF point p sits at world (E0 + x, N0 - z, H0 + y): in the site frame, translate by O - S.
            s.setLocalTranslation(site.worldToJme(new Vec3(o.easting(), o.northing(), o.height())));
        } else {
            // Model frame point = glTF point p + origin o (in glTF axes); world = T + s R(alpha) axes(p + o)
            // = toWorld(o) + s R(alpha) axes(p). The world point of o is computed in double and only its
            // distance from the site origin becomes a float: o and T may each be millions of metres.
            Node holder = new Node(s.getName() + "#placement");
            double[] originInWorld = placement.toWorld(o.easting(), o.height(), -o.northing());
            s.setLocalTranslation(Vector3f.ZERO);
            Node axes = new Node("axes");
            if (placement.zUp()) {
                axes.setLocalRotation(new Quaternion().fromAngleAxis(-FastMath.HALF_PI, Vector3f.UNIT_X));
            }
            axes.attachChild(s);
            holder.attachChild(axes);
            holder.setLocalScale((float) placement.scale());
            holder.setLocalRotation(new Quaternion().fromAngleAxis((float) placement.alpha(), Vector3f.UNIT_Y));
            holder.setLocalTranslation(site.worldToJme(new Vec3(originInWorld[0], originInWorld[1], originInWorld[2])));
            s = holder;
        }
        model().attachChild(s);
        models.add(m);
        styler.apply(model(), styles.get(Branch.MODEL));
    }

    /** Attaches a Spatial to the augmentation branch (in jME site coordinates) with the branch's style. */
    public void addAugmentation(Spatial s) {
        RenderThreadWarden.check(augmentation());
        augmentation().attachChild(s);
        styler.apply(augmentation(), styles.get(Branch.AUGMENTATION));
    }

    /** Removes an augmentation. */
    public void removeAugmentation(Spatial s) {
        RenderThreadWarden.check(augmentation());
        augmentation().detachChild(s);
        styler.forget(s);
    }

    /** The current style of a branch. */
    public DisplayStyle style(Branch b) {
        return styles.get(b);
    }

    /** Sets the style of a branch and restyles it now. */
    public void setStyle(Branch b, DisplayStyle style) {
        RenderThreadWarden.check(roots.get(b));
        styles.put(b, Objects.requireNonNull(style, "style"));
        styler.apply(roots.get(b), style);
    }

    /** True when the default lights are on. */
    public boolean lightsOn() {
        return lightsOn;
    }

    /**
     * Switches the scene's default lights (ambient, sun and fill) on or off. With them off, lit surfaces
     * show only the lights the models bring (KHR_lights_punctual), so they are dark where there are
     * none; lines, points and unlit styles are not affected. For a flat, unlit look use
     * {@link DisplayStyle#withLit(boolean) DisplayStyle.withLit(false)}.
     */
    public void setLightsOn(boolean on) {
        roots.values().forEach(RenderThreadWarden::check);
        if (on == lightsOn) {
            return;
        }
        lightsOn = on;
        for (Node n : roots.values()) {
            for (Light l : lights) {
                if (on) {
                    n.addLight(l);
                } else {
                    n.removeLight(l);
                }
            }
        }
    }

    /** Shows or hides the virtual model without touching the augmentation. */
    public void setModelVisible(boolean visible) {
        RenderThreadWarden.check(model());
        model().setCullHint(visible && !styles.get(Branch.MODEL).invisible() ? Spatial.CullHint.Inherit
                : Spatial.CullHint.Always);
    }

    /** Updates logical then geometric state of both roots (call once a frame on the render thread). */
    public void update(float tpf) {
        roots.values().forEach(RenderThreadWarden::check);
        for (Node n : roots.values()) {
            n.updateLogicalState(tpf);
        }
        for (Node n : roots.values()) {
            n.updateGeometricState();
        }
    }
}
