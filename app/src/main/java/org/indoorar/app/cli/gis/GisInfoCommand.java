package org.indoorar.app.cli.gis;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.LayerSummary;
import org.indoorar.gis.layer.Layers;
import org.indoorar.gis.model.SiteLoader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar gis info FILE...}: the layers of GIS files. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = {"Show the layers of GIS files (.gpkg, .geojson).",
                "",
                "For each layer: CRS, feature count and geometry types, bounds (also in the site CRS), attribute "
                        + "names, the role it would have (buildings, blocks, points, floor plan) and any bad "
                        + "features."})
public final class GisInfoCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "GIS files (.gpkg, .geojson)")
    List<Path> files;

    @Option(names = "--crs", defaultValue = "EPSG:32188", paramLabel = "CRS",
            description = "Site CRS to show the bounds in (default: ${DEFAULT-VALUE}, NAD83 / MTM zone 8)")
    String crs;

    @Override
    public Integer call() {
        Crs site = GisCli.crs(crs);
        PrintWriter out = spec.commandLine().getOut();
        for (Path f : files) {
            if (!Files.exists(f)) {
                throw new UserError(f + ": no such file");
            }
            List<FeatureLayer> layers;
            try {
                layers = Layers.read(f);
            } catch (IOException e) {
                throw new UserError(f + ": cannot read: " + UserError.reason(e), e);
            }
            out.println(f.getFileName() + ": " + layers.size() + (layers.size() == 1 ? " layer" : " layers"));
            for (FeatureLayer l : layers) {
                String text;
                try {
                    text = LayerSummary.describe(l, site);
                } catch (IllegalArgumentException e) {
                    throw new UserError(f + ": layer '" + l.name() + "': " + e.getMessage(), e);
                }
                out.print(text);
                out.println("  role:       " + SiteLoader.roleOf(l).name().toLowerCase(java.util.Locale.ROOT).replace('_', ' '));
            }
        }
        out.flush();
        return ExitCodes.OK;
    }
}
