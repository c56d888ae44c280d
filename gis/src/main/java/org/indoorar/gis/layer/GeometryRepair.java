package org.indoorar.gis.layer;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryCollection;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.geom.util.GeometryFixer;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.locationtech.jts.operation.valid.TopologyValidationError;

/**
 * Checks a feature's geometry and repairs an invalid one with JTS's {@link GeometryFixer},
 * recording what was wrong, within a {@link RepairBudget}. Nothing is dropped without an issue
 * saying so.
 */
final class GeometryRepair {

    private GeometryRepair() {
    }

    /**
     * The geometry to keep (the input when valid, the repair otherwise) or null when it cannot be
     * kept (JTS cannot repair it, or the repair is beyond the budget); in both latter cases an
     * issue is added.
     */
    static Geometry checked(Geometry g, String source, String layer, String featureId, List<LayerIssue> issues,
                            RepairBudget budget) {
        if (g == null) {
            return null;
        }
        IsValidOp op = new IsValidOp(g);
        TopologyValidationError err = op.getValidationError();
        if (err == null) {
            return g;
        }
        Coordinate at = err.getCoordinate();
        String what = err.getMessage() + (at == null ? "" : " at (" + fmt(at.x) + " " + fmt(at.y) + ")");
        String beyond = budget.spend(g);
        if (beyond != null) {
            issues.add(new LayerIssue(source, layer, featureId, LayerIssue.Severity.LEFT_OUT,
                    "invalid " + g.getGeometryType() + " (" + what + ") not repaired: " + beyond));
            return null;
        }
        Geometry fixed = GeometryFixer.fix(g);
        if (g instanceof Polygonal) {
            fixed = polygonalPart(fixed);
        }
        if (fixed == null || fixed.isEmpty()) {
            issues.add(new LayerIssue(source, layer, featureId, LayerIssue.Severity.LEFT_OUT,
                    "invalid " + g.getGeometryType() + " (" + what + ") that JTS cannot repair"));
            return null;
        }
        String change = String.format(java.util.Locale.ROOT, "area %.2f -> %.2f", g.getArea(), fixed.getArea());
        issues.add(new LayerIssue(source, layer, featureId, LayerIssue.Severity.REPAIRED,
                "invalid " + g.getGeometryType() + " (" + what + ") repaired with GeometryFixer as "
                        + fixed.getGeometryType() + ", " + change));
        return fixed;
    }

    /** The polygons of a fixed geometry (a fix can return a collection with lines), or null. */
    private static Geometry polygonalPart(Geometry g) {
        if (g instanceof Polygonal) {
            return g;
        }
        if (g instanceof GeometryCollection) {
            List<Polygon> polys = new ArrayList<>();
            for (int i = 0; i < g.getNumGeometries(); i++) {
                Geometry part = g.getGeometryN(i);
                for (int j = 0; j < part.getNumGeometries(); j++) {
                    if (part.getGeometryN(j) instanceof Polygon p && !p.isEmpty()) {
                        polys.add(p);
                    }
                }
            }
            if (polys.isEmpty()) {
                return null;
            }
            return polys.size() == 1 ? polys.get(0)
                    : g.getFactory().createMultiPolygon(polys.toArray(new Polygon[0]));
        }
        return null;
    }

    private static String fmt(double v) {
        return String.format(java.util.Locale.ROOT, "%.3f", v);
    }
}
