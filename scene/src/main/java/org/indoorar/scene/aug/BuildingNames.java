package org.indoorar.scene.aug;

import com.jme3.asset.AssetManager;
import com.jme3.font.BitmapText;
import com.jme3.material.Material;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.material.RenderState.FaceCullMode;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.shape.Quad;
import com.jme3.bounding.BoundingBox;
import com.jme3.bounding.BoundingVolume;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.util.List;
import java.util.Objects;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.graph.SceneGraph;

/**
 * The thesis's "building names" visual cue (Figure 4.9, Rendering Attributes): a caption with each
 * building's name floating above its roof, facing the viewer and never smaller than the readable
 * minimum, with a dark plate behind the text, drawn over the model, and decluttered
 * ({@link LabelDeclutter}: where names would overlap, the building that looks biggest keeps its
 * name). A building is any Spatial of the virtual model carrying a non-blank String user datum
 * {@link #NAME_KEY} (the GIS extruder writes each building's name there, as a glTF extra).
 *
 * <p>The captions live in the augmentation branch, so they stay visible when the model is made
 * transparent or hidden (AR mode). Call {@link #refresh} after adding models while shown.
 * Not thread-safe: use on the render thread once the scene is attached.
 */
public final class BuildingNames {

    /** User-data key (glTF node extra) holding a building's name. */
    public static final String NAME_KEY = "name";

    private final SceneGraph scene;
    private final AssetManager assets;
    private final Camera viewer;
    private final float lineHeight;
    private final float minPixels;
    private final ColorRGBA color;
    private final Node cues = new Node("building-names");
    private boolean shown;

    /**
     * @param scene      the scene whose model branch holds the buildings
     * @param assets     asset manager (the font)
     * @param viewer     the camera the captions face
     * @param lineHeight caption line height near the viewer, metres (3 m reads well on a campus)
     * @param minPixels  the smallest on-screen line height ({@link CaptionControl#thesisMinimumPixels})
     */
    public BuildingNames(SceneGraph scene, AssetManager assets, Camera viewer, float lineHeight, float minPixels) {
        this.scene = Objects.requireNonNull(scene, "scene");
        this.assets = Objects.requireNonNull(assets, "assets");
        this.viewer = Objects.requireNonNull(viewer, "viewer");
        if (!(lineHeight > 0) || !(minPixels >= 0)) {
            throw new IllegalArgumentException("line height must be positive and the pixel minimum not negative");
        }
        this.lineHeight = lineHeight;
        this.minPixels = minPixels;
        this.color = new ColorRGBA(1f, 0.97f, 0.8f, 1f);
        cues.addControl(new LabelDeclutter(viewer));
    }

    /** True while the names are shown. */
    public boolean shown() {
        return shown;
    }

    /** Shows or hides the names (showing builds them from the models loaded now). */
    public void setShown(boolean on) {
        if (on == shown) {
            return;
        }
        shown = on;
        if (on) {
            refresh();
            scene.addAugmentation(cues);
        } else {
            scene.removeAugmentation(cues);
        }
    }

    private static final java.util.regex.Pattern CODE_FIRST = java.util.regex.Pattern.compile("^([A-Z0-9]{1,5}) - .+");
    private static final java.util.regex.Pattern CODE_LAST = java.util.regex.Pattern.compile(".+ \\(([A-Z0-9]{1,5})\\)$");

    /**
     * The short form shown where the full name does not fit: the building code of names like
     * "H - Henry F. Hall Building" or "Vanier Library (VL)", else the element id when it is shorter
     * than the name; null when there is none.
     */
    static String shortName(String name, String id) {
        java.util.regex.Matcher m = CODE_FIRST.matcher(name);
        if (m.matches()) {
            return m.group(1);
        }
        m = CODE_LAST.matcher(name);
        if (m.matches()) {
            return m.group(1);
        }
        return id != null && !id.isBlank() && id.length() < name.length() ? id : null;
    }

    /** Rebuilds the captions from the buildings in the model branch now. Returns how many buildings are named. */
    public int refresh() {
        cues.detachAllChildren();
        scene.model().updateGeometricState();
        scene.model().depthFirstTraversal(s -> {
            if (s.getUserData(NAME_KEY) instanceof String name && !name.isBlank()) {
                Vector3f top = roofCentre(s);
                if (top != null) {
                    top.addLocal(0, lineHeight, 0);
                    String group = "building:" + cues.getQuantity() + ":" + name;
                    String shortName = shortName(name, ElementIds.of(s));
                    for (String text : shortName == null ? List.of(name) : List.of(name, shortName)) {
                        Node c = Captions.create(assets, text, color, top, lineHeight, viewer, minPixels, ElementIds.of(s));
                        c.setName("building-name:" + text);
                        c.setUserData(LabelDeclutter.GROUP_KEY, group);
                        if (s.getWorldBound() instanceof BoundingBox bb) {
                            c.setUserData(LabelDeclutter.SIZE_KEY, 2 * Math.hypot(bb.getXExtent(), bb.getZExtent()));
                        }
                        addBacking(c);
                        cues.attachChild(c);
                    }
                }
            }
        });
        if (shown) {
            scene.addAugmentation(cues); // restyles the new captions with the branch's style
        }
        java.util.Set<Object> groups = new java.util.HashSet<>();
        cues.getChildren().forEach(c -> groups.add(c.getUserData(LabelDeclutter.GROUP_KEY)));
        return groups.size();
    }

    /**
     * A dark, half-transparent plate behind the text, so a name reads over sky, roofs and video
     * alike.
     */
    private void addBacking(Node caption) {
        caption.depthFirstTraversal(x -> {
            if (x instanceof BitmapText t && t.getParent() != null) {
                float pad = 0.15f * t.getLineHeight();
                float w = t.getLineWidth() + 2 * pad;
                float h = t.getHeight() + 2 * pad;
                Geometry plate = new Geometry("building-name-plate", new Quad(w, h));
                Material m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
                m.setColor("Color", new ColorRGBA(0.05f, 0.07f, 0.12f, 0.8f));
                m.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
                m.getAdditionalRenderState().setFaceCullMode(FaceCullMode.Off);
                m.getAdditionalRenderState().setDepthWrite(false);
                m.getAdditionalRenderState().setDepthTest(false);
                plate.setMaterial(m);
                plate.setQueueBucket(Bucket.Transparent);
                // the text's box is centred on the anchor: (-w/2, +h/2) is its top-left corner
                plate.setLocalTranslation(-w / 2, -h / 2, -0.05f * t.getLineHeight());
                t.getParent().attachChildAt(plate, 0);
                // Names are never hidden by buildings, and the text is drawn after its plate: the
                // translucent bucket comes after the transparent one.
                t.setQueueBucket(Bucket.Translucent);
                t.depthFirstTraversal(g -> {
                    if (g instanceof Geometry geo) {
                        geo.getMaterial().getAdditionalRenderState().setDepthTest(false);
                    }
                });
            }
        });
    }

    /** The captions' node (in the augmentation branch while shown). */
    public Node node() {
        return cues;
    }

    /** The centre of the top face of the Spatial's world bound (jME site coordinates), or null without geometry. */
    private static Vector3f roofCentre(Spatial s) {
        BoundingVolume b = s.getWorldBound();
        if (b instanceof BoundingBox bb) {
            return new Vector3f(bb.getCenter().x, bb.getCenter().y + bb.getYExtent(), bb.getCenter().z);
        }
        return b == null ? null : b.getCenter().clone();
    }
}
