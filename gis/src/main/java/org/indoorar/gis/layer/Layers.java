package org.indoorar.gis.layer;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.indoorar.gis.GisDataException;

/** Reads GIS layers from a file, choosing the format by the file's extension. */
public final class Layers {

    private Layers() {
    }

    /**
     * Every layer in the file: each feature table of a GeoPackage ({@code .gpkg}), or the one layer
     * of a GeoJSON file ({@code .geojson}, {@code .json}). See {@link GeoPackageLayers} and
     * {@link GeoJsonLayers} for what each accepts and the limits of each.
     */
    public static List<FeatureLayer> read(Path file) throws IOException, GisDataException {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".gpkg")) {
            return GeoPackageLayers.readAll(file);
        }
        if (n.endsWith(".geojson") || n.endsWith(".json")) {
            if (!java.nio.file.Files.exists(file)) {
                throw new GisDataException(file, "no such file");
            }
            return List.of(GeoJsonLayers.read(file));
        }
        throw new GisDataException(file, "unknown layer format (expected .gpkg GeoPackage or .geojson GeoJSON)");
    }
}
