package org.indoorar.scene.aug;

import com.jme3.asset.AssetManager;
import com.jme3.font.BitmapFont;
import com.jme3.font.BitmapText;
import com.jme3.font.Rectangle;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Node;
import org.indoorar.scene.graph.ElementIds;

/**
 * 3D caption text (a marker's Caption, a room name): a BitmapText centred on its anchor, under a
 * Node carrying a {@link CaptionControl}. Sizes in metres, positions in jME site coordinates.
 */
public final class Captions {

    /** jME's bundled font. */
    public static final String FONT = "Interface/Fonts/Default.fnt";

    private Captions() {
    }

    /**
     * Makes a caption at {@code anchor}.
     *
     * @param assets     asset manager (the font)
     * @param text       the text, one or more lines
     * @param color      text colour
     * @param anchor     where the caption's centre is, jME site coordinates
     * @param lineHeight height of a line at the closest distances, metres
     * @param viewer     the camera it faces
     * @param minPixels  minimum on-screen line height (see {@link CaptionControl#thesisMinimumPixels})
     * @param elementId  element id to tag it with (null for none)
     */
    public static Node create(AssetManager assets, String text, ColorRGBA color, Vector3f anchor, float lineHeight,
                              Camera viewer, float minPixels, String elementId) {
        BitmapFont font = assets.loadFont(FONT);
        BitmapText t = new BitmapText(font);
        t.setSize(1f); // one line = 1 unit before scaling
        t.setColor(color);
        t.setText(text);
        t.setQueueBucket(Bucket.Transparent);
        // A little slack: a box exactly as wide as the text wraps some texts ("MB") onto two lines.
        float w = t.getLineWidth() + 0.05f * t.getLineHeight();
        float h = t.getHeight();
        t.setBox(new Rectangle(-w / 2, h / 2, w, h));
        t.setAlignment(BitmapFont.Align.Center);
        t.setLocalTranslation(0, 0, 0);
        Node holder = new Node("caption:" + text);
        Node scaled = new Node("caption-text");
        scaled.setLocalScale(lineHeight / t.getLineHeight());
        scaled.attachChild(t);
        holder.attachChild(scaled);
        holder.setLocalTranslation(anchor);
        holder.addControl(new CaptionControl(viewer, lineHeight, 1f, minPixels));
        if (elementId != null) {
            ElementIds.set(holder, elementId);
        }
        holder.setUserData("indoorar:caption", text);
        return holder;
    }
}
