package org.indoorar.app.ar;

import java.util.Objects;

import org.indoorar.common.geom.Vec3;

/**
 * Another user to stand in the 3D view (immutable).
 *
 * @param key        what tells users apart (the same key keeps its figure, moved)
 * @param name       the caption over the figure
 * @param world      the user's camera (their eyes), world metres (E, N, H)
 * @param headingDeg where they look, degrees clockwise from north (NaN: the figure keeps facing north)
 */
public record UserFigure(String key, String name, Vec3 world, double headingDeg) {

    public UserFigure {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(world, "world");
    }
}
