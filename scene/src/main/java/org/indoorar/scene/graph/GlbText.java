package org.indoorar.scene.graph;

import com.jme3.asset.AssetManager;
import com.jme3.font.BitmapCharacter;
import com.jme3.font.BitmapCharacterSet;
import com.jme3.font.BitmapFont;
import com.jme3.font.BitmapText;
import com.jme3.math.ColorRGBA;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Node;
import java.util.List;
import java.util.Map;

/**
 * A VRML Text kept by the converter as a node extra ({@link #EXTRA}, written by
 * {@code VrmlToGltf.TEXT_EXTRA}), drawn with jME's bitmap font.
 */
final class GlbText {

    /** The node extra of a VRML Text. */
    static final String EXTRA = "indoorar:text";

    /** Name prefix of the Spatial drawing a node's text. */
    static final String NODE = "indoorar-text";

    private GlbText() {
    }

    /**
     * Draws the text in the node's x-y plane, facing +z: each line's baseline {@code size * spacing}
     * below the one before, the first on y = 0, justified at x = 0 (BEGIN: starting there, MIDDLE:
     * centred, END: ending there); lines stack upwards when topToBottom is false and are written
     * backwards when leftToRight is. Family and style are not applied (one bitmap font), nor the
     * minor justification.
     *
     * @return the text's Spatial, or null when the extra has no lines or no positive size
     */
    static Node draw(AssetManager assets, Map<?, ?> t) {
        if (!(t.get("lines") instanceof List<?> lines) || lines.isEmpty() || !(t.get("size") instanceof Number size)
                || !(size.doubleValue() > 0) || !Double.isFinite(size.doubleValue())) {
            return null;
        }
        double spacing = t.get("spacing") instanceof Number sp ? sp.doubleValue() : 1;
        String justify = t.get("justify") instanceof String j ? j : "BEGIN";
        boolean leftToRight = !Boolean.FALSE.equals(t.get("leftToRight"));
        boolean topToBottom = !Boolean.FALSE.equals(t.get("topToBottom"));
        ColorRGBA color = ColorRGBA.White.clone();
        if (t.get("color") instanceof List<?> c && c.size() == 4 && c.stream().allMatch(Number.class::isInstance)) {
            color = new ColorRGBA(f(c.get(0)), f(c.get(1)), f(c.get(2)), f(c.get(3)));
        }
        BitmapFont font = assets.loadFont("Interface/Fonts/Default.fnt");
        BitmapCharacterSet cs = font.getCharSet();
        // The font's line height is the Text's size (VRML puts lines size x spacing apart), so capitals
        // are about three quarters of it; the baseline is the foot of an "H".
        float textSize = size.floatValue() * cs.getRenderedSize() / cs.getLineHeight();
        float scale = textSize / cs.getRenderedSize();
        BitmapCharacter h = cs.getCharacter('H');
        float baseline = (h != null ? h.getYOffset() + h.getHeight() : cs.getBase()) * scale;
        Node holder = new Node(NODE + ":" + lines.get(0));
        for (int i = 0; i < lines.size(); i++) {
            String line = String.valueOf(lines.get(i));
            if (!leftToRight) {
                line = new StringBuilder(line).reverse().toString();
            }
            if (line.isEmpty()) {
                continue;
            }
            BitmapText bt = new BitmapText(font);
            bt.setSize(textSize);
            bt.setColor(color);
            bt.setText(line);
            bt.setQueueBucket(Bucket.Transparent);
            float w = bt.getLineWidth();
            float x = switch (justify) {
                case "MIDDLE" -> -w / 2;
                case "END" -> -w;
                default -> 0;
            };
            // BitmapText hangs below its origin: lift it by the font's baseline so the baseline is at y
            float y = (float) ((topToBottom ? -i : i) * size.doubleValue() * spacing) + baseline;
            bt.setLocalTranslation(x, y, 0);
            holder.attachChild(bt);
        }
        return holder;
    }

    private static float f(Object o) {
        return ((Number) o).floatValue();
    }
}
