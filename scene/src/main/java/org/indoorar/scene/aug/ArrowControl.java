package org.indoorar.scene.aug;

import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.scene.control.AbstractControl;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * The navigation arrow: each frame it sits a little ahead of and below the user (the camera),
 * points from there toward the next point of the path, and glides back and forth along that
 * direction to draw the eye. When the user comes within {@code reachMetres} of the next point it
 * moves on to the following one; after the last point it stays aimed at it.
 *
 * <p>Put it on a Spatial built along local +z (such as {@link Shapes3D#arrow}) attached directly
 * under a root in jME site coordinates. Path points are in jME site coordinates, metres. Render
 * thread only.
 */
public final class ArrowControl extends AbstractControl {

    private final Camera user;
    private final List<Vector3f> path;
    private final float reachMetres;
    private final float ahead;
    private final float below;
    private final float amplitude;
    private final float periodSeconds;
    private int next;
    private float time;

    /**
     * @param user          the camera whose location is the user
     * @param path          the path's points, jME site coordinates (at least one)
     * @param reachMetres   distance at which a point counts as reached
     * @param ahead         how far in front of the user the arrow sits, metres
     * @param below         how far below the eye, metres
     * @param amplitude     amplitude of the glide along the aim, metres (0 for none)
     * @param periodSeconds period of the glide, seconds
     */
    public ArrowControl(Camera user, List<Vector3f> path, float reachMetres, float ahead, float below,
                        float amplitude, float periodSeconds) {
        this.user = Objects.requireNonNull(user, "user");
        if (path.isEmpty()) {
            throw new IllegalArgumentException("the path needs at least one point");
        }
        if (!(periodSeconds > 0) || !(reachMetres >= 0)) {
            throw new IllegalArgumentException("period must be > 0 and reach >= 0");
        }
        this.path = new ArrayList<>();
        path.forEach(p -> this.path.add(p.clone()));
        this.reachMetres = reachMetres;
        this.ahead = ahead;
        this.below = below;
        this.amplitude = amplitude;
        this.periodSeconds = periodSeconds;
    }

    /** Defaults: reach 1 m, 1.5 m ahead, 0.4 m below the eye, 10 cm glide every 1.5 s. */
    public static ArrowControl of(Camera user, List<Vector3f> path) {
        return new ArrowControl(user, path, 1f, 1.5f, 0.4f, 0.1f, 1.5f);
    }

    /** Index of the path point aimed at. */
    public int nextIndex() {
        return next;
    }

    /** The path point aimed at, jME site coordinates. */
    public Vector3f target() {
        return path.get(next).clone();
    }

    /** Where the arrow is anchored before the glide: ahead of and below the user. */
    public Vector3f anchor() {
        Vector3f fwd = user.getDirection().clone();
        fwd.y = 0;
        if (fwd.lengthSquared() < 1e-8f) {
            fwd.set(user.getUp()).y = 0;
        }
        fwd.normalizeLocal();
        return user.getLocation().add(fwd.mult(ahead)).subtractLocal(0, below, 0);
    }

    @Override
    protected void controlUpdate(float tpf) {
        time += tpf;
        Vector3f eye = user.getLocation();
        while (next < path.size() - 1 && horizontal(eye, path.get(next)) <= reachMetres) {
            next++;
        }
        Vector3f base = anchor();
        Vector3f aim = path.get(next).subtract(base);
        if (aim.lengthSquared() < 1e-10f) {
            aim = user.getDirection().clone();
        }
        aim.normalizeLocal();
        Vector3f up = FastMath.abs(aim.y) > 0.999f ? user.getDirection() : Vector3f.UNIT_Y;
        Quaternion rot = new Quaternion();
        rot.lookAt(aim, up);
        float glide = amplitude * FastMath.sin(FastMath.TWO_PI * time / periodSeconds);
        spatial.setLocalRotation(rot);
        spatial.setLocalTranslation(base.addLocal(aim.mult(glide)));
    }

    private static float horizontal(Vector3f a, Vector3f b) {
        float dx = a.x - b.x;
        float dz = a.z - b.z;
        return FastMath.sqrt(dx * dx + dz * dz);
    }

    @Override
    protected void controlRender(RenderManager rm, ViewPort vp) {
    }
}
