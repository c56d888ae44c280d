package org.indoorar.config.library;

import java.util.List;
import java.util.Objects;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.joml.Matrix3d;
import org.joml.Matrix4d;
import org.joml.Matrix4dc;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * One marker of the library: an immutable, validated value.
 *
 * <p>Frames and units: {@code location} is the marker's centre in world coordinates (E, N, H,
 * metres); {@code normal} points out of the wall toward the viewer; {@code up} is the printed up
 * arrow, made orthogonal to the normal and unit length by the constructor; {@code direction} is the
 * reference edge direction V of the configuration (kept as given; informative); {@code sideMm} is the
 * side of the black square in millimetres. The adjustments of the thesis (Section 3.4):
 * {@code translation} in metres (world axes) is added to the tracked user location,
 * {@code rotation} in radians about the world x, y, z axes is added to the tracked orientation,
 * {@code scale} multiplies the tracked offset of the camera from the marker, per marker axis.
 *
 * <p>The marker frame (DESIGN.md): origin at the centre, z = normal, y = up, x = y cross z.
 *
 * @param note free text kept with the marker, e.g. the thesis's pattern file name after a legacy
 *             import; may be null
 */
public record MarkerEntry(int markerId, String linkId, String caption, double sideMm,
                          Vec3 location, Vec3 normal, Vec3 up, Vec3 direction,
                          Vec3 translation, Vec3 rotation, Vec3 scale, String note) {

    /** The smallest angle allowed between the up direction and the normal, in degrees. */
    public static final double MIN_UP_NORMAL_ANGLE_DEG = 10.0;

    public MarkerEntry {
        Objects.requireNonNull(linkId, "linkId");
        caption = caption == null ? "" : caption;
        Objects.requireNonNull(location, "location");
        Objects.requireNonNull(normal, "normal");
        Objects.requireNonNull(up, "up");
        direction = direction == null ? Vec3.ZERO : direction;
        translation = translation == null ? Vec3.ZERO : translation;
        rotation = rotation == null ? Vec3.ZERO : rotation;
        scale = scale == null ? Vec3.ONE : scale;
        if (markerId < 0) {
            throw new IllegalArgumentException("marker id " + markerId + " is negative");
        }
        if (!(sideMm > 0) || !Double.isFinite(sideMm)) {
            throw new IllegalArgumentException("PatternSideDimension must be a positive number of millimetres, got " + sideMm);
        }
        requireFinite("AbsoluteLocationInWorld", location);
        requireFinite("NormalVector", normal);
        requireFinite("UpDirection", up);
        requireFinite("DirectionVector", direction);
        requireFinite("Translation", translation);
        requireFinite("Rotation", rotation);
        requireFinite("Scale", scale);
        if (normal.length() < 1e-9) {
            throw new IllegalArgumentException("NormalVector is zero");
        }
        if (up.length() < 1e-9) {
            throw new IllegalArgumentException("UpDirection is zero");
        }
        normal = unit(normal);
        double angle = Math.toDegrees(up.angle(normal));
        if (angle < MIN_UP_NORMAL_ANGLE_DEG || angle > 180 - MIN_UP_NORMAL_ANGLE_DEG) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "UpDirection is %.1f degrees from the NormalVector; it must be at least %.0f degrees away",
                    Math.min(angle, 180 - angle), MIN_UP_NORMAL_ANGLE_DEG));
        }
        double along = up.dot(normal);
        up = Math.abs(along) < 1e-15 ? unit(up) : unit(up.minus(normal.times(along)));
    }

    /**
     * The unit vector along v; a vector already of unit length (to rounding) is kept as it is, so
     * that load, save and load again give the very same numbers.
     */
    private static Vec3 unit(Vec3 v) {
        double len2 = v.dot(v);
        return Math.abs(len2 - 1) < 1e-14 ? v : v.normalized();
    }

    private static void requireFinite(String what, Vec3 v) {
        if (!v.isFinite()) {
            throw new IllegalArgumentException(what + " has a coordinate that is not a finite number: " + v);
        }
    }

    /** The side of the black square in metres. */
    public double sideMetres() {
        return sideMm / 1000.0;
    }

    /** The marker frame's x axis in world coordinates: up cross normal (to the viewer's right). */
    public Vec3 right() {
        return up.cross(normal);
    }

    /**
     * The marker's pose in the world, T_WM: maps marker-frame points (metres) to world points.
     * A new matrix on every call.
     */
    public Matrix4d worldFromMarker() {
        Vec3 x = right();
        return new Matrix4d(
                x.x(), x.y(), x.z(), 0,
                up.x(), up.y(), up.z(), 0,
                normal.x(), normal.y(), normal.z(), 0,
                location.x(), location.y(), location.z(), 1);
    }

    /**
     * The four corners in the marker frame, metres, in OpenCV's order: top-left, top-right,
     * bottom-right, bottom-left.
     */
    public List<Vec3> cornersInMarker() {
        double h = sideMetres() / 2;
        return List.of(new Vec3(-h, h, 0), new Vec3(h, h, 0), new Vec3(h, -h, 0), new Vec3(-h, -h, 0));
    }

    /** The four corners in world coordinates, in OpenCV's order. */
    public List<Vec3> cornersInWorld() {
        Vec3 x = right();
        double h = sideMetres() / 2;
        return cornersInMarker().stream()
                .map(c -> location.plus(x.times(c.x())).plus(up.times(c.y())))
                .toList();
    }

    /**
     * The user's (camera's) pose in the world, T_WU = T_WM . T_MU^-1 with the adjustments and
     * the tracking scale applied.
     *
     * @param cameraFromMarker T_CM: maps marker-frame points (metres) into the camera frame
     *                         (OpenCV: x right, y down, z forward) — what solvePnP returns
     * @param trackingScale    s: the camera's offset from the marker is multiplied by s (a 1:s paper
     *                         map: one real metre is s virtual metres); 1 for a building
     */
    public Pose userInWorld(Matrix4dc cameraFromMarker, double trackingScale) {
        if (!(trackingScale > 0) || !Double.isFinite(trackingScale)) {
            throw new IllegalArgumentException("tracking scale must be a positive number, got " + trackingScale);
        }
        Matrix4d markerFromCamera = new Matrix4d(cameraFromMarker).invert();
        Vector3d offset = markerFromCamera.getTranslation(new Vector3d());
        offset.mul(scale.x(), scale.y(), scale.z()).mul(trackingScale);
        Matrix4d wm = worldFromMarker();
        Vector3d position = wm.transformPosition(offset, new Vector3d());
        position.add(translation.x(), translation.y(), translation.z());

        Matrix3d rWm = wm.get3x3(new Matrix3d());
        Matrix3d rMc = markerFromCamera.get3x3(new Matrix3d());
        Quaterniond q = new Quaterniond().setFromNormalized(rWm.mul(rMc));
        Quaterniond adjust = new Quaterniond().rotationZYX(rotation.z(), rotation.y(), rotation.x());
        q.premul(adjust).normalize();
        return new Pose(Vec3.of(position), org.indoorar.common.geom.Quat.of(q));
    }

    /**
     * The marker's pose in the camera, T_CM = T_WU^-1 . T_WM, for a user (camera) pose in the world:
     * what the tracker should see. The inverse of {@link #userInWorld} for a marker without
     * adjustments and a tracking scale of 1; used to predict a newly seen marker from the last pose.
     *
     * @param userInWorld camera centre in world coordinates and the rotation of camera-frame vectors
     *                    (OpenCV axes) into world
     */
    public Matrix4d cameraFromMarker(Pose userInWorld) {
        // Subtract the marker's location before inverting, so no large coordinate enters the product.
        Vec3 rel = userInWorld.position().minus(location);
        Matrix4d worldFromCameraLocal = new Pose(rel, userInWorld.rotation()).toMatrix();
        Matrix4d markerRotation = worldFromMarker().setTranslation(0, 0, 0);
        return worldFromCameraLocal.invert().mul(markerRotation);
    }

    /** This marker with another id (everything else kept). */
    public MarkerEntry withMarkerId(int id) {
        return new MarkerEntry(id, linkId, caption, sideMm, location, normal, up, direction,
                translation, rotation, scale, note);
    }
}
