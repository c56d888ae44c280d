package org.indoorar.tracking.synth;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;

/**
 * What the synthetic camera sees: the markers of a library (on their walls, at their exact world
 * poses) and the textured surfaces behind them.
 *
 * @param library  the markers; their poses and sides come from the library entries
 * @param surfaces the planes of the background (walls, floor, ceiling), world frame
 */
public record SynthScene(MarkerLibrary library, List<Surface> surfaces) {

    public SynthScene {
        Objects.requireNonNull(library, "library");
        surfaces = List.copyOf(surfaces);
    }

    /**
     * A scene made from a library alone: one wall through each marker (markers on the same plane
     * share it), a floor {@code floorBelow} metres below the lowest marker and a ceiling
     * {@code ceilingAbove} metres above the highest.
     */
    public static SynthScene aroundMarkers(MarkerLibrary library, double floorBelow, double ceilingAbove) {
        List<Surface> s = new ArrayList<>();
        double minZ = Double.POSITIVE_INFINITY;
        double maxZ = Double.NEGATIVE_INFINITY;
        for (MarkerEntry m : library.markers()) {
            minZ = Math.min(minZ, m.location().z());
            maxZ = Math.max(maxZ, m.location().z());
            Surface wall = isHorizontal(m.normal())
                    ? new Surface(Surface.Kind.WALL, m.location(), m.normal(), m.right())
                    : Surface.wall(m.location(), m.normal());
            boolean known = s.stream().anyMatch(o -> o.normal().dot(wall.normal()) > 1 - 1e-9
                    && Math.abs(o.normal().dot(wall.point().minus(o.point()))) < 1e-6);
            if (!known) {
                s.add(wall);
            }
        }
        if (!library.markers().isEmpty()) {
            Vec3 any = library.markers().get(0).location();
            s.add(Surface.horizontal(Surface.Kind.FLOOR, new Vec3(any.x(), any.y(), minZ - floorBelow)));
            s.add(Surface.horizontal(Surface.Kind.CEILING, new Vec3(any.x(), any.y(), maxZ + ceilingAbove)));
        }
        return new SynthScene(library, s);
    }

    private static boolean isHorizontal(Vec3 n) {
        return Math.abs(n.z()) > 0.99;
    }
}
