package org.indoorar.gis.layer;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.crs.CrsTransform;
import org.locationtech.jts.geom.Envelope;

/**
 * A layer as read from a file: its features in the layer's own CRS, with what reading found wrong.
 *
 * @param source the file name the layer came from (for messages)
 * @param name the layer name (GeoPackage table, GeoJSON {@code name} member or file name)
 * @param crs the CRS the coordinates are in
 * @param attributeNames the attribute names, in file order
 * @param features the features, in file order
 * @param issues features that were repaired or left out, and why
 */
public record FeatureLayer(String source, String name, Crs crs, List<String> attributeNames,
                           List<Feature> features, List<LayerIssue> issues) {

    public FeatureLayer {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(crs, "crs");
        attributeNames = List.copyOf(attributeNames);
        features = List.copyOf(features);
        issues = List.copyOf(issues);
    }

    /** The bounds of all geometries, in the layer's CRS (null envelope when there are none). */
    public Envelope bounds() {
        Envelope e = new Envelope();
        for (Feature f : features) {
            if (f.geometry() != null) {
                e.expandToInclude(f.geometry().getEnvelopeInternal());
            }
        }
        return e;
    }

    /**
     * This layer with every geometry transformed to {@code target}, in double precision.
     *
     * @throws IllegalArgumentException if Proj4J knows one of the CRSs not
     */
    public FeatureLayer transformedTo(Crs target) {
        if (crs.equals(target)) {
            return this;
        }
        CrsTransform t = CrsTransform.create(crs, target);
        List<Feature> out = new ArrayList<>(features.size());
        for (Feature f : features) {
            out.add(f.geometry() == null ? f : f.withGeometry(t.transform(f.geometry())));
        }
        return new FeatureLayer(source, name, target, attributeNames, out, issues);
    }

    /** The feature with this id, or null. */
    public Feature feature(String id) {
        for (Feature f : features) {
            if (f.id().equals(id)) {
                return f;
            }
        }
        return null;
    }
}
