package org.indoorar.gis.layer;

import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.indoorar.gis.crs.Crs;
import org.locationtech.jts.geom.Envelope;

/** A text description of a layer for {@code indoorar gis info}: name, CRS, features, geometry types, bounds, attributes. */
public final class LayerSummary {

    private LayerSummary() {
    }

    /**
     * Lines describing the layer; bounds are given in the layer's CRS and, when it differs, in
     * {@code site} too.
     */
    public static String describe(FeatureLayer l, Crs site) {
        StringBuilder sb = new StringBuilder();
        sb.append("layer '").append(l.name()).append("' (").append(l.source()).append(")\n");
        sb.append("  crs:        ").append(l.crs()).append('\n');
        Map<String, Integer> types = new TreeMap<>();
        int noGeometry = 0;
        for (Feature f : l.features()) {
            if (f.geometry() == null) {
                noGeometry++;
            } else {
                types.merge(f.geometry().getGeometryType(), 1, Integer::sum);
            }
        }
        sb.append("  features:   ").append(l.features().size());
        if (!types.isEmpty() || noGeometry > 0) {
            sb.append(" (");
            StringBuilder t = new StringBuilder();
            types.forEach((k, v) -> t.append(t.length() > 0 ? ", " : "").append(v).append(' ').append(k));
            if (noGeometry > 0) {
                t.append(t.length() > 0 ? ", " : "").append(noGeometry).append(" without geometry");
            }
            sb.append(t).append(')');
        }
        sb.append('\n');
        sb.append("  bounds:     ").append(bounds(l.bounds(), geographic(l.crs()))).append(" (").append(l.crs()).append(")\n");
        if (!l.crs().equals(site) && !l.features().isEmpty()) {
            sb.append("              ").append(bounds(l.transformedTo(site).bounds(), geographic(site))).append(" (").append(site).append(")\n");
        }
        sb.append("  attributes: ").append(l.attributeNames().isEmpty() ? "(none)" : String.join(", ", l.attributeNames())).append('\n');
        if (!l.issues().isEmpty()) {
            sb.append("  issues:     ").append(l.issues().size()).append('\n');
            for (LayerIssue i : l.issues()) {
                sb.append("    ").append(i).append('\n');
            }
        }
        return sb.toString();
    }

    private static boolean geographic(Crs crs) {
        try {
            return org.indoorar.gis.crs.CrsTransform.isGeographic(crs);
        } catch (IllegalArgumentException e) {
            return false;
        }
    }

    /** Degrees to 7 decimals (about 1 cm), metres to the millimetre. */
    static String bounds(Envelope e, boolean degrees) {
        if (e.isNull()) {
            return "(empty)";
        }
        String f = degrees ? "%.7f" : "%.3f";
        return String.format(Locale.ROOT, "x " + f + " .. " + f + ", y " + f + " .. " + f,
                e.getMinX(), e.getMaxX(), e.getMinY(), e.getMaxY());
    }
}
