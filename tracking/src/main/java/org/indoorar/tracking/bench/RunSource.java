package org.indoorar.tracking.bench;

import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;

/**
 * Frames for the whole-run tables ({@link WholeRunTable}): JPEG-encoded frames, as a recording
 * holds them, with the true camera pose of each, the marker library and the camera.
 */
public interface RunSource extends AutoCloseable {

    /** What the tables call this source (a recording's file name, or the synthetic scenario). */
    String name();

    MarkerLibrary library();

    CameraIntrinsics intrinsics();

    int frameCount();

    /** The frame's time, milliseconds from the start. */
    long timeMs(int i);

    /** Frame {@code i} as the JPEG bytes of the recording. */
    byte[] jpeg(int i);

    /** The true camera pose in the world at frame {@code i} (OpenCV camera axes), or null when the truth has no row for it. */
    Pose truth(int i);

    @Override
    void close();
}
