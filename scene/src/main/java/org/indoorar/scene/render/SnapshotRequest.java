package org.indoorar.scene.render;

import java.util.Objects;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.DisplayStyle;

/**
 * What {@link ModelSnapshot} renders. Immutable.
 *
 * @param width       image width, pixels
 * @param height      image height, pixels
 * @param eye         viewpoint in the world (E, N, H metres), or null to frame the whole model
 *                    from the south-west, above
 * @param lookAt      the world point looked at, or null for the model's centre
 * @param fovYDegrees vertical field of view, degrees
 * @param style       how the model is displayed
 * @param viewpoint   name of one of the model's viewpoints (glTF cameras, VRML Viewpoints) to render
 *                    from instead of {@code eye} and {@code lookAt}, with its field of view; or null
 * @param buildingNames true to show the building-name cues ({@link org.indoorar.scene.aug.BuildingNames})
 */
public record SnapshotRequest(int width, int height, Vec3 eye, Vec3 lookAt, double fovYDegrees, DisplayStyle style,
                              String viewpoint, boolean buildingNames) {

    /** A request without a model viewpoint and without building names. */
    public SnapshotRequest(int width, int height, Vec3 eye, Vec3 lookAt, double fovYDegrees, DisplayStyle style) {
        this(width, height, eye, lookAt, fovYDegrees, style, null, false);
    }

    public SnapshotRequest {
        if (width < 16 || height < 16 || width > 8192 || height > 8192) {
            throw new IllegalArgumentException("image size must be 16..8192 pixels a side: " + width + "x" + height);
        }
        if (!(fovYDegrees > 1 && fovYDegrees < 170)) {
            throw new IllegalArgumentException("field of view must be in (1, 170) degrees: " + fovYDegrees);
        }
        Objects.requireNonNull(style, "style");
        if (viewpoint != null && (eye != null || lookAt != null)) {
            throw new IllegalArgumentException("a model viewpoint and an eye or look-at point exclude each other");
        }
    }

    /** This request rendered from the model's viewpoint {@code name}. */
    public SnapshotRequest withViewpoint(String name) {
        return new SnapshotRequest(width, height, eye, lookAt, fovYDegrees, style, name, buildingNames);
    }

    /** This request with or without the building names. */
    public SnapshotRequest withBuildingNames(boolean on) {
        return new SnapshotRequest(width, height, eye, lookAt, fovYDegrees, style, viewpoint, on);
    }

    /** 800x600, framing the whole model, 50 degrees, solid and lit. */
    public static SnapshotRequest defaults() {
        return new SnapshotRequest(800, 600, null, null, 50, DisplayStyle.DEFAULT);
    }
}
