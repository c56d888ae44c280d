package org.indoorar.scene.graph;

/**
 * How one branch of the scene is displayed. Immutable.
 *
 * @param mode         solid, wireframe or point cloud
 * @param transparency 0 = as authored (opaque), 1 = invisible; in between the material's alpha is
 *                     multiplied by {@code 1 - transparency} and the geometry is blended
 * @param lit          true: the authored (lit, PBR) materials under the scene's lights; false: flat
 *                     unlit colours (base colour, base texture and vertex colours), the thesis's
 *                     "lights off"
 * @param pointSize    point size in pixels for {@link DisplayMode#POINT_CLOUD}
 */
public record DisplayStyle(DisplayMode mode, double transparency, boolean lit, float pointSize) {

    /** Solid, opaque, lit. */
    public static final DisplayStyle DEFAULT = new DisplayStyle(DisplayMode.SOLID, 0, true, 3);

    public DisplayStyle {
        if (mode == null) {
            throw new IllegalArgumentException("mode is null");
        }
        if (!(transparency >= 0 && transparency <= 1)) {
            throw new IllegalArgumentException("transparency must be in [0, 1] (0 opaque, 1 invisible): " + transparency);
        }
        if (!(pointSize > 0)) {
            throw new IllegalArgumentException("point size must be > 0: " + pointSize);
        }
    }

    public DisplayStyle withMode(DisplayMode m) {
        return new DisplayStyle(m, transparency, lit, pointSize);
    }

    public DisplayStyle withTransparency(double t) {
        return new DisplayStyle(mode, t, lit, pointSize);
    }

    public DisplayStyle withLit(boolean l) {
        return new DisplayStyle(mode, transparency, l, pointSize);
    }

    /** True when nothing of the branch is drawn. */
    public boolean invisible() {
        return transparency >= 1;
    }
}
