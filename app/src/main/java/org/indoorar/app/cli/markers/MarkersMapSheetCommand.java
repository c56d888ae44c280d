package org.indoorar.app.cli.markers;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.app.cli.library.Libraries;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.Layers;
import org.indoorar.markers.Paper;
import org.indoorar.markers.map.MapSheet;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar markers map-sheet}: the paper campus map of Case Study 3, with its marker and library. */
@Command(name = "map-sheet", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Draw the campus map at 1:S on paper with a marker on it, and write the marker's library.",
                "",
                "The footprints of the GIS layer are drawn north up at the scale asked for, or at the first "
                        + "larger round scale that fits the paper (said on the output). The marker is printed in the "
                        + "map's lower-right corner; its library entry puts the campus where the paper lies: its "
                        + "location is the world point under its centre, its face up, its arrow to the north. Track "
                        + "it with the tracking scale of the map (track --scale S): a camera 0.4 m above the paper "
                        + "is 0.4 S m above the campus.",
                "",
                "Example:",
                "  indoorar markers map-sheet --campus data/sample/campus --scale 500 \\",
                "      --library-out map-markers.xml --out map.pdf"})
public final class MarkersMapSheetCommand implements Callable<Integer> {

    static final class Source {
        @Option(names = "--campus", paramLabel = "DIR", description = "A campus folder (campus.properties names its layer).")
        Path campus;

        @Option(names = "--gis", paramLabel = "LAYER", description = "A footprint layer (.gpkg, .geojson).")
        Path gis;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Source source;

    @Option(names = "--layer", paramLabel = "NAME", description = "The layer of a GeoPackage with several (default: the first).")
    String layerName;

    @Option(names = "--library-out", required = true, paramLabel = "FILE", description = "The library to write (the map's marker).")
    Path libraryOut;

    @Option(names = "--out", required = true, paramLabel = "PDF", description = "The PDF to write.")
    Path out;

    @Option(names = "--scale", defaultValue = "500", paramLabel = "S", description = "The map's scale 1:S (default ${DEFAULT-VALUE}).")
    int scale;

    @Option(names = "--paper", defaultValue = "a4", paramLabel = "P", description = "a4, letter or a3 (default ${DEFAULT-VALUE}).")
    String paper;

    @Option(names = "--centre", paramLabel = "E,N,H", converter = Vec3Converter.class,
            description = "The world point at the map's centre: the map is cut at the paper at exactly 1:S.")
    Vec3 centre;

    @Option(names = "--marker-id", defaultValue = "0", paramLabel = "N", description = "The marker's id in DICT_4X4_50 (default ${DEFAULT-VALUE}).")
    int markerId;

    @Option(names = "--marker-mm", defaultValue = "40", paramLabel = "S", description = "The marker's side, mm (default ${DEFAULT-VALUE}).")
    double markerMm;

    @Option(names = "--ground", defaultValue = "0", paramLabel = "H", description = "The campus ground's height, m (default ${DEFAULT-VALUE}).")
    double ground;

    @Option(names = "--label", defaultValue = "name", paramLabel = "ATTR", description = "The attribute that labels a footprint (default ${DEFAULT-VALUE}; 'none' for no labels).")
    String label;

    @Option(names = "--png", paramLabel = "FILE", description = "Also render the sheet to a PNG (at --dpi).")
    Path png;

    @Option(names = "--dpi", defaultValue = "150", paramLabel = "N", description = "The PNG's resolution (default ${DEFAULT-VALUE}).")
    int dpi;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        Paper p;
        try {
            p = Paper.named(paper);
        } catch (IllegalArgumentException e) {
            throw new UserError("--paper: " + e.getMessage());
        }
        if (scale < 1 || scale > 1_000_000) {
            throw new UserError("--scale " + scale + " is out of range 1 to 1000000");
        }
        if (markerId < 0 || markerId >= 50) {
            throw new UserError("--marker-id " + markerId + " is not in DICT_4X4_50 (ids 0 to 49)");
        }
        if (!(markerMm >= 10 && markerMm <= 200)) {
            throw new UserError("--marker-mm " + markerMm + " is out of range 10 to 200");
        }
        if (!out.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".pdf")) {
            throw new UserError("--out " + out + ": the map sheet is written as a .pdf");
        }
        String title;
        String crsName = "EPSG:32188";
        Path layerFile;
        if (source.campus != null) {
            Campus c = Campus.read(source.campus);
            layerFile = c.gisIfPresent().orElseThrow(() -> new UserError(
                    source.campus.resolve(Campus.FILE) + ": no 'gis' key (the footprint layer)"));
            title = c.name();
            crsName = c.crs() != null ? c.crs() : crsName;
        } else {
            layerFile = source.gis;
            title = layerFile.getFileName().toString();
        }
        OutputPaths.refuseOverwritingInputs(List.of(OutputPaths.named("layer", layerFile)),
                List.of(OutputPaths.named("--out", out), OutputPaths.named("--library-out", libraryOut)));
        FeatureLayer layer;
        try {
            List<FeatureLayer> layers = Layers.read(layerFile);
            layer = layerName == null ? layers.get(0) : layers.stream().filter(l -> l.name().equals(layerName))
                    .findFirst().orElseThrow(() -> new UserError(layerFile + ": no layer '" + layerName + "'"));
            layer = layer.transformedTo(Crs.parse(crsName));
        } catch (GisDataException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            throw new UserError(layerFile + ": " + e.getMessage());
        }
        MapSheet.Options o = new MapSheet.Options(title, scale, p, centre, markerId, markerMm, ground,
                label.equalsIgnoreCase("none") ? null : label);
        MapSheet.Layout l;
        try {
            l = MapSheet.layOut(layer, o);
        } catch (IllegalArgumentException e) {
            throw new UserError(layerFile + ": " + e.getMessage());
        }
        new MapSheet().write(layer, l, o, out);
        Libraries.save(MapSheet.library(l, crsName), libraryOut);
        if (png != null) {
            if (dpi < 36 || dpi > 600) {
                throw new UserError("--dpi " + dpi + " is out of range 36 to 600");
            }
            MapSheet.renderPng(out, png, dpi);
        }
        PrintWriter w = spec.commandLine().getOut();
        if (l.scale() != scale) {
            w.printf(Locale.ROOT, "the map does not fit %s at 1:%d: drawn at 1:%d%n", p.name().toLowerCase(Locale.ROOT),
                    scale, l.scale());
        } else if (!l.whole()) {
            w.printf(Locale.ROOT, "the map is cut at the paper's edge at 1:%d%n", scale);
        }
        var m = l.marker();
        w.printf(Locale.ROOT, "%s: %s at 1:%d, %s %s, %d footprints%n", out, title, l.scale(),
                p.name().toLowerCase(Locale.ROOT), l.landscape() ? "landscape" : "portrait", layer.features().size());
        w.printf(Locale.ROOT, "%s: marker %d (%.0f mm) at E %.3f, N %.3f, H %.3f, face up, arrow north%n", libraryOut,
                m.markerId(), m.sideMm(), m.location().x(), m.location().y(), m.location().z());
        w.printf(Locale.ROOT, "track it with the map's tracking scale: indoorar track --library %s --scale %d ...%n",
                libraryOut, l.scale());
        w.flush();
        return ExitCodes.OK;
    }
}
