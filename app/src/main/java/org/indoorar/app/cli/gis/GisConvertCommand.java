package org.indoorar.app.cli.gis;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.GeoPackageLayers;
import org.indoorar.gis.layer.Layers;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar gis convert IN --out OUT}: between GeoPackage and GeoJSON, optionally to another CRS. */
@Command(name = "convert", mixinStandardHelpOptions = true,
        description = {"Convert GIS layers between GeoPackage and GeoJSON, optionally to another CRS.",
                "",
                "A .gpkg output takes every layer; a .geojson output takes one (choose with --layer). GeoJSON is "
                        + "written as RFC 7946 (WGS 84) unless --keep-crs or --crs names another CRS."})
public final class GisConvertCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "IN", description = "The input (.gpkg, .geojson)")
    Path in;

    @Option(names = "--out", required = true, paramLabel = "OUT", description = "The output (.gpkg, .geojson)")
    Path out;

    @Option(names = "--crs", paramLabel = "CRS", description = "Transform to this CRS (e.g. EPSG:32188); default: keep each layer's own CRS")
    String crs;

    @Option(names = "--keep-crs", description = "GeoJSON: keep the layer's CRS (legacy crs member) instead of WGS 84")
    boolean keepCrs;

    @Option(names = "--layer", paramLabel = "NAME", description = "The layer to write to GeoJSON (default: the only one)")
    String layer;

    @Override
    public Integer call() {
        if (!Files.exists(in)) {
            throw new UserError(in + ": no such file");
        }
        String o = out.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean gpkg = o.endsWith(".gpkg");
        if (!gpkg && !o.endsWith(".geojson") && !o.endsWith(".json")) {
            throw new UserError("--out " + out + ": write .gpkg or .geojson");
        }
        if (out.toAbsolutePath().normalize().equals(in.toAbsolutePath().normalize())) {
            throw new UserError("--out " + out + ": the output must not be the input");
        }
        Crs target = crs == null ? null : GisCli.crs(crs);
        List<FeatureLayer> layers;
        try {
            layers = Layers.read(in);
        } catch (IOException e) {
            throw new UserError(in + ": cannot read: " + UserError.reason(e), e);
        }
        PrintWriter err = spec.commandLine().getErr();
        List<FeatureLayer> converted = new ArrayList<>();
        for (FeatureLayer l : layers) {
            GisCli.printIssues(l.issues(), err);
            try {
                converted.add(target == null ? l : l.transformedTo(target));
            } catch (IllegalArgumentException e) {
                throw new UserError(in + ": layer '" + l.name() + "': " + e.getMessage(), e);
            }
        }
        try {
            if (gpkg) {
                GeoPackageLayers.write(out, converted);
            } else {
                FeatureLayer one = pick(converted);
                converted = List.of(one);
                GeoJsonLayers.write(out, one, !keepCrs && target == null || target != null && target.equals(Crs.WGS84));
            }
        } catch (IllegalArgumentException e) {
            throw new UserError(out + ": " + e.getMessage(), e);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        PrintWriter p = spec.commandLine().getOut();
        for (FeatureLayer l : converted) {
            p.println("wrote layer '" + l.name() + "' (" + l.features().size() + " features) to " + out);
        }
        p.flush();
        return ExitCodes.OK;
    }

    private FeatureLayer pick(List<FeatureLayer> layers) {
        if (layer != null) {
            return layers.stream().filter(l -> l.name().equals(layer)).findFirst().orElseThrow(() -> new UserError(
                    in + ": no layer '" + layer + "' (layers: " + layers.stream().map(FeatureLayer::name).toList() + ")"));
        }
        if (layers.size() != 1) {
            throw new UserError(in + " has " + layers.size() + " layers; choose one with --layer "
                    + layers.stream().map(FeatureLayer::name).toList());
        }
        return layers.get(0);
    }
}
