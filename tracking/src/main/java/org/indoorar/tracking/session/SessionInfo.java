package org.indoorar.tracking.session;

import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;

/**
 * What a session opened, told once before the first frame.
 *
 * @param source     the source in words (the file, folder or camera), for messages
 * @param width      frame width, pixels
 * @param height     frame height, pixels
 * @param fps        the source's nominal frame rate (0 when it does not say)
 * @param frameCount frames the source announces, or -1 for a live camera (or a source that does not say)
 * @param live       a live camera: frames are dropped when the tracker falls behind
 * @param library    the marker library, with the tracking scale applied
 * @param intrinsics the camera, for exactly the frames' size
 */
public record SessionInfo(String source, int width, int height, double fps, int frameCount, boolean live,
                          MarkerLibrary library, CameraIntrinsics intrinsics) {
}
