/**
 * Recordings rendered by jMonkeyEngine for measuring the tracker on image formation it was not
 * made around: lit, textured walls, markers as mipmapped and anisotropically filtered textures,
 * MSAA, perspective-correct projection with a pinhole camera's exact intrinsics.
 *
 * <p>{@link org.indoorar.scene.video.VideoRenderer} draws a camera pose of any scene (loaded .glb
 * models, the built-in {@link org.indoorar.scene.video.Corridor}, and the markers of a library as
 * printed sheets); {@link org.indoorar.scene.video.CorridorPaths} holds the named camera paths of
 * the corridor. Marker cell patterns come in as plain pixels ({@link
 * org.indoorar.scene.video.MarkerPicture}): this module has no OpenCV.
 */
package org.indoorar.scene.video;
