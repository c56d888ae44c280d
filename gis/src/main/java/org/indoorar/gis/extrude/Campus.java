package org.indoorar.gis.extrude;

import java.util.List;
import java.util.Objects;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.model.Block;
import org.indoorar.gis.model.PointObject;
import org.locationtech.jts.geom.Envelope;

/**
 * The campus in 3D, in world coordinates: extruded buildings, ground polygons and placed point
 * objects, all in one site CRS.
 *
 * @param crs the site CRS of every coordinate
 * @param buildings the extruded buildings
 * @param blocks the ground polygons (laid with {@link Extruder#ground})
 * @param points the point objects, placed as instances of their model
 */
public record Campus(Crs crs, List<ExtrudedBuilding> buildings, List<Block> blocks, List<PointObject> points) {

    public Campus {
        Objects.requireNonNull(crs, "crs");
        buildings = List.copyOf(buildings);
        blocks = List.copyOf(blocks);
        points = List.copyOf(points);
    }

    /** Horizontal bounds of everything, metres. */
    public Envelope bounds() {
        Envelope e = new Envelope();
        buildings.forEach(b -> e.expandToInclude(b.building().footprint().getEnvelopeInternal()));
        blocks.forEach(b -> e.expandToInclude(b.area().getEnvelopeInternal()));
        points.forEach(p -> e.expandToInclude(p.x(), p.y()));
        return e;
    }

    /** The lowest base level, block level or point height, metres (0 when empty). */
    public double lowestLevel() {
        double z = Double.POSITIVE_INFINITY;
        for (ExtrudedBuilding b : buildings) {
            z = Math.min(z, b.building().baseLevel());
        }
        for (Block b : blocks) {
            z = Math.min(z, b.level());
        }
        for (PointObject p : points) {
            z = Math.min(z, p.z());
        }
        return Double.isInfinite(z) ? 0 : z;
    }

    public long triangleCount() {
        return buildings.stream().mapToLong(ExtrudedBuilding::triangleCount).sum();
    }
}
