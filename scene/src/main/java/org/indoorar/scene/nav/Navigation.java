package org.indoorar.scene.nav;

import com.jme3.renderer.Camera;

/**
 * A navigation behaviour: moves a camera from one frame's input. Implementations keep only their
 * own parameters (an orbit's centre and distance); the camera holds the pose. Render thread only.
 */
public interface Navigation {

    /** Which behaviour this is. */
    NavigationKind kind();

    /** Moves {@code cam} for {@code tpf} seconds of {@code input}. */
    void apply(Camera cam, NavInput input, float tpf);
}
