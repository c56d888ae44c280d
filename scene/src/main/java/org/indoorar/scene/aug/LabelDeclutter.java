package org.indoorar.scene.aug;

import com.jme3.bounding.BoundingBox;
import com.jme3.bounding.BoundingVolume;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.control.AbstractControl;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;

/**
 * Hides labels that would overlap a more important one on screen, as map labelling does: the
 * children of the controlled Node, those whose labelled thing looks biggest from the viewer first
 * ({@link #SIZE_KEY} over distance), each kept when its screen rectangle (from its world bound)
 * clears every label kept so far by a margin, hidden otherwise. Runs each frame before the
 * children are drawn, after the captions have turned and scaled.
 *
 * <p>Uses the camera given, so both eyes of a stereo view hide the same labels. Render thread only.
 */
public final class LabelDeclutter extends AbstractControl {

    /** User-data key on a label: the size of what it labels, metres (bigger wins a place first). */
    public static final String SIZE_KEY = "indoorar:labelledSize";
    /**
     * User-data key on a label: the group of alternative labels it belongs to (a String); of a group,
     * the first in child order that fits is shown (a full name, then a short one), the rest hidden.
     */
    public static final String GROUP_KEY = "indoorar:labelGroup";

    private final Camera viewer;
    private float marginPixels = 4;
    private int hidden;

    public LabelDeclutter(Camera viewer) {
        this.viewer = Objects.requireNonNull(viewer, "viewer");
    }

    /** Labels (groups of alternatives) that found no place in the last frame. */
    public int hidden() {
        return hidden;
    }

    /** Sets the space kept between labels, pixels (default 4). */
    public void setMarginPixels(float px) {
        if (!(px >= 0)) {
            throw new IllegalArgumentException("margin must be >= 0: " + px);
        }
        marginPixels = px;
    }

    @Override
    protected void controlUpdate(float tpf) {
        // the rectangles need the world bounds after the geometric update: see controlRender
    }

    @Override
    protected void controlRender(RenderManager rm, ViewPort vp) {
        declutter();
    }

    /** Decides which labels show, now (also called every frame before they are drawn). */
    public void declutter() {
        if (!(spatial instanceof Node n)) {
            return;
        }
        // Alternatives of one label, in child order; a label without a group is a group of its own.
        java.util.Map<Object, List<Spatial>> groups = new java.util.LinkedHashMap<>();
        for (Spatial c : n.getChildren()) {
            Object key = c.getUserData(GROUP_KEY);
            groups.computeIfAbsent(key != null ? key : c, k -> new ArrayList<>()).add(c);
        }
        List<List<Spatial>> order = new ArrayList<>(groups.values());
        Vector3f eye = viewer.getLocation();
        // Biggest on screen first: the labelled thing's size (user data SIZE_KEY, metres) over its
        // distance; labels without a size count as 1 m.
        order.sort(Comparator.comparingDouble(g -> -priority(g.get(0), eye)));
        List<float[]> kept = new ArrayList<>();
        int h = 0;
        for (List<Spatial> group : order) {
            boolean placed = false;
            for (Spatial s : group) {
                float[] r = placed ? null : screenRect(s);
                boolean show = r != null && kept.stream().noneMatch(k -> overlap(r, k));
                if (show) {
                    kept.add(r);
                    placed = true;
                    s.setCullHint(Spatial.CullHint.Inherit);
                } else {
                    s.setCullHint(Spatial.CullHint.Always);
                }
            }
            if (!placed) {
                h++;
            }
        }
        hidden = h;
    }

    private boolean overlap(float[] r, float[] k) {
        return r[0] < k[2] + marginPixels && k[0] < r[2] + marginPixels
                && r[1] < k[3] + marginPixels && k[1] < r[3] + marginPixels;
    }

    private static double priority(Spatial s, Vector3f eye) {
        double size = s.getUserData(SIZE_KEY) instanceof Number n ? n.doubleValue() : 1;
        return size / Math.max(1e-3, s.getWorldTranslation().distance(eye));
    }

    /** The label's screen rectangle {minX, minY, maxX, maxY}, or null when it is behind the viewer. */
    private float[] screenRect(Spatial s) {
        BoundingVolume bv = s.getWorldBound();
        if (!(bv instanceof BoundingBox b)) {
            return null;
        }
        Vector3f c = b.getCenter();
        Vector3f e = b.getExtent(null);
        float[] r = {Float.MAX_VALUE, Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE};
        Vector3f corner = new Vector3f();
        Vector3f screen = new Vector3f();
        for (int i = 0; i < 8; i++) {
            corner.set(c.x + ((i & 1) == 0 ? -e.x : e.x), c.y + ((i & 2) == 0 ? -e.y : e.y),
                    c.z + ((i & 4) == 0 ? -e.z : e.z));
            if (viewer.getDirection().dot(corner.subtract(viewer.getLocation())) <= viewer.getFrustumNear()) {
                return null;
            }
            viewer.getScreenCoordinates(corner, screen);
            r[0] = Math.min(r[0], screen.x);
            r[1] = Math.min(r[1], screen.y);
            r[2] = Math.max(r[2], screen.x);
            r[3] = Math.max(r[3], screen.y);
        }
        return r;
    }
}
