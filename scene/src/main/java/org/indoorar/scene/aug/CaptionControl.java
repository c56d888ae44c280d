package org.indoorar.scene.aug;

import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.scene.control.AbstractControl;
import java.util.Objects;

/**
 * Keeps a caption facing the viewer and readable: each frame the Spatial is turned so its local
 * +z (the front of a BitmapText) points at the camera with its +y along the camera's up, and
 * scaled so its text stays at least {@code minPixels} high on screen (the thesis found 25 pt the
 * minimum legible size at 800x600; give the height of the text's line at scale 1 in metres).
 *
 * <p>Uses the camera given (not the one of the viewport drawn), so the same orientation serves
 * both eyes in stereo. One Control per Spatial; render thread only.
 */
public final class CaptionControl extends AbstractControl {

    private final Camera viewer;
    private final float lineHeight;
    private final float minPixels;
    private final float baseScale;

    /**
     * @param viewer     the camera to face
     * @param lineHeight height of one text line at local scale 1, metres
     * @param baseScale  local scale when the caption is close enough to be readable
     * @param minPixels  minimum on-screen height of a line, pixels of the viewer's viewport
     */
    public CaptionControl(Camera viewer, float lineHeight, float baseScale, float minPixels) {
        this.viewer = Objects.requireNonNull(viewer, "viewer");
        if (!(lineHeight > 0) || !(baseScale > 0) || !(minPixels >= 0)) {
            throw new IllegalArgumentException("line height and scale must be > 0, minimum pixels >= 0");
        }
        this.lineHeight = lineHeight;
        this.baseScale = baseScale;
        this.minPixels = minPixels;
    }

    /** The minimum height the thesis found legible, scaled to a viewport height: 25 px at 600 px. */
    public static float thesisMinimumPixels(int viewportHeight) {
        return 25f * viewportHeight / 600f;
    }

    /** Focal length of the camera in pixels (vertical), from its frustum. */
    static float focalPixels(Camera cam) {
        return cam.getHeight() * cam.getFrustumNear() / (cam.getFrustumTop() - cam.getFrustumBottom());
    }

    @Override
    protected void controlUpdate(float tpf) {
        Vector3f pos = spatial.getParent() != null
                ? spatial.getParent().localToWorld(spatial.getLocalTranslation(), null)
                : spatial.getLocalTranslation().clone();
        Vector3f toViewer = viewer.getLocation().subtract(pos);
        float dist = toViewer.length();
        if (dist < 1e-6f) {
            return;
        }
        toViewer.divideLocal(dist);
        Vector3f up = viewer.getUp();
        if (FastMath.abs(up.dot(toViewer)) > 0.999f) {
            up = viewer.getLeft().negate();
        }
        Quaternion worldRot = new Quaternion();
        worldRot.lookAt(toViewer, up);
        if (spatial.getParent() != null) {
            Quaternion parentInv = spatial.getParent().getWorldRotation().inverse();
            worldRot = parentInv.mult(worldRot);
        }
        spatial.setLocalRotation(worldRot);
        float parentScale = spatial.getParent() != null ? spatial.getParent().getWorldScale().y : 1f;
        // on-screen height = lineHeight * scale * parentScale * f / depth; keep it >= minPixels
        Vector3f dir = viewer.getDirection();
        float depth = Math.max(viewer.getFrustumNear(), pos.subtract(viewer.getLocation()).dot(dir));
        float needed = minPixels * depth / (focalPixels(viewer) * lineHeight * parentScale);
        spatial.setLocalScale(Math.max(baseScale, needed));
    }

    @Override
    protected void controlRender(RenderManager rm, ViewPort vp) {
    }
}
