/**
 * The jMonkeyEngine scene graph of IndoorAR: the site frame (world &lt;-&gt; site &lt;-&gt; jME), the
 * camera conversion from an OpenCV pose and intrinsics, and the two branches of the thesis (the
 * virtual model and the augmentation) with their display modes.
 *
 * <p>Sibling packages of the same half of the scene module: {@code org.indoorar.scene.pick}
 * (manual and automatic picking), {@code org.indoorar.scene.aug} (captions, arrow, defect marks,
 * paths, video background), {@code org.indoorar.scene.nav} (orbit, fly, drive, stereo) and
 * {@code org.indoorar.scene.render} (offscreen rendering). The VRML97 converter lives in
 * {@code org.indoorar.scene.vrml}.
 *
 * <p>Frames and units: world coordinates are doubles in metres (E, N, H); jME coordinates are
 * floats relative to the site origin (x = E - E0, y = H - H0, z = -(N - N0)).
 */
package org.indoorar.scene.graph;
