package org.indoorar.scene.graph;

/** How a branch's geometry is drawn. */
public enum DisplayMode {
    /** Filled triangles. */
    SOLID,
    /** Triangle edges only. */
    WIREFRAME,
    /** The vertices only, as points of {@link DisplayStyle#pointSize()} pixels (always unlit). */
    POINT_CLOUD
}
