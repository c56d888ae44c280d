package org.indoorar.scene.nav;

import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;

/**
 * The factory of navigation behaviours, and the behaviours themselves. A behaviour leaves the
 * camera exactly as it is when every axis it uses is zero (a fly camera given only a zoom keeps its
 * roll; a drive camera given only up or pitch is not levelled).
 */
public final class Navigations {

    /** Pitch is kept within +-89 degrees so the view never flips over the vertical. */
    static final float MAX_PITCH = 89 * FastMath.DEG_TO_RAD;

    private Navigations() {
    }

    /**
     * Creates the behaviour the user chose, starting from the camera's current pose; an orbit
     * turns around the point {@code orbitDistance} metres ahead of the camera.
     */
    public static Navigation create(NavigationKind kind, Camera cam, NavSpeeds speeds, float orbitDistance) {
        return switch (kind) {
            case ORBIT -> new Orbit(cam.getLocation().add(cam.getDirection().mult(orbitDistance)), speeds);
            case FLY -> new Fly(speeds);
            case DRIVE -> new Drive(speeds);
        };
    }

    /** Pitch of a direction above the horizontal, radians. */
    static float pitchOf(Vector3f dir) {
        return FastMath.asin(FastMath.clamp(dir.y / dir.length(), -1, 1));
    }

    /** Heading of a direction about the vertical (0 = -z, i.e. north), radians, counter-clockwise. */
    static float yawOf(Vector3f dir) {
        return FastMath.atan2(-dir.x, -dir.z);
    }

    static Vector3f direction(float yaw, float pitch) {
        float c = FastMath.cos(pitch);
        return new Vector3f(-FastMath.sin(yaw) * c, FastMath.sin(pitch), -FastMath.cos(yaw) * c);
    }

    static void look(Camera cam, float yaw, float pitch) {
        cam.lookAtDirection(direction(yaw, pitch), Vector3f.UNIT_Y);
    }

    /** Orbit around a centre. */
    public static final class Orbit implements Navigation {
        private final Vector3f centre;
        private final NavSpeeds speeds;

        Orbit(Vector3f centre, NavSpeeds speeds) {
            this.centre = centre.clone();
            this.speeds = speeds;
        }

        /** The centre, jME site coordinates. */
        public Vector3f centre() {
            return centre.clone();
        }

        @Override
        public NavigationKind kind() {
            return NavigationKind.ORBIT;
        }

        @Override
        public void apply(Camera cam, NavInput in, float tpf) {
            if (in.isIdle()) {
                return;
            }
            Vector3f offset = cam.getLocation().subtract(centre);
            float dist = Math.max(1e-3f, offset.length());
            Vector3f view = offset.negate();
            float yaw = yawOf(view) + in.yaw() * speeds.radiansPerSecond() * tpf;
            float pitch = FastMath.clamp(pitchOf(view) - in.pitch() * speeds.radiansPerSecond() * tpf, -MAX_PITCH, MAX_PITCH);
            dist *= (float) Math.pow(speeds.zoomPerSecond(), -in.zoom() * tpf);
            Vector3f fwd = new Vector3f(-FastMath.sin(yaw), 0, -FastMath.cos(yaw));
            Vector3f right = new Vector3f(FastMath.cos(yaw), 0, -FastMath.sin(yaw));
            float step = speeds.metresPerSecond() * tpf;
            centre.addLocal(fwd.mult(in.forward() * step)).addLocal(right.mult(in.right() * step))
                    .addLocal(0, in.up() * step, 0);
            Vector3f dir = direction(yaw, pitch);
            cam.setLocation(centre.subtract(dir.mult(dist)));
            cam.lookAtDirection(dir, Vector3f.UNIT_Y);
        }
    }

    /** Free flight. */
    public static final class Fly implements Navigation {
        private final NavSpeeds speeds;

        Fly(NavSpeeds speeds) {
            this.speeds = speeds;
        }

        @Override
        public NavigationKind kind() {
            return NavigationKind.FLY;
        }

        @Override
        public void apply(Camera cam, NavInput in, float tpf) {
            if (in.forward() == 0 && in.right() == 0 && in.up() == 0 && in.yaw() == 0 && in.pitch() == 0) {
                return; // zoom is not flying: the camera keeps its pose, roll and all
            }
            Vector3f d = cam.getDirection();
            float yaw = yawOf(d) + in.yaw() * speeds.radiansPerSecond() * tpf;
            float pitch = FastMath.clamp(pitchOf(d) + in.pitch() * speeds.radiansPerSecond() * tpf, -MAX_PITCH, MAX_PITCH);
            look(cam, yaw, pitch);
            float step = speeds.metresPerSecond() * tpf;
            Vector3f right = cam.getLeft().negate();
            cam.setLocation(cam.getLocation().add(cam.getDirection().mult(in.forward() * step))
                    .addLocal(right.mult(in.right() * step)).addLocal(0, in.up() * step, 0));
        }
    }

    /** Walking on a level at a fixed eye height. */
    public static final class Drive implements Navigation {
        private final NavSpeeds speeds;

        Drive(NavSpeeds speeds) {
            this.speeds = speeds;
        }

        @Override
        public NavigationKind kind() {
            return NavigationKind.DRIVE;
        }

        @Override
        public void apply(Camera cam, NavInput in, float tpf) {
            if (in.forward() == 0 && in.right() == 0 && in.yaw() == 0) {
                return; // up, pitch and zoom are not driving: the camera keeps its pose
            }
            float yaw = yawOf(cam.getDirection()) + in.yaw() * speeds.radiansPerSecond() * tpf;
            look(cam, yaw, 0);
            float step = speeds.metresPerSecond() * tpf;
            Vector3f fwd = new Vector3f(-FastMath.sin(yaw), 0, -FastMath.cos(yaw));
            Vector3f right = new Vector3f(FastMath.cos(yaw), 0, -FastMath.sin(yaw));
            cam.setLocation(cam.getLocation().add(fwd.mult(in.forward() * step)).addLocal(right.mult(in.right() * step)));
        }
    }

    /** Rotation helper for tests and callers: the camera rotation of a yaw and pitch. */
    public static Quaternion rotation(float yaw, float pitch) {
        Camera c = new Camera(1, 1);
        look(c, yaw, pitch);
        return c.getRotation().clone();
    }
}
