package org.indoorar.app.cli.gis;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.track.TrackLayers;
import org.indoorar.common.pose.TrackedPose;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar gis track POSES --out track.gpkg}: a recorded walk as a GIS point layer. */
@Command(name = "track", mixinStandardHelpOptions = true,
        description = {"Write a recorded walk as a GIS point layer (GeoPackage or GeoJSON).",
                "",
                "One point per frame with frame, time_ms, tracked, heading_deg, markers and the camera rotation; "
                        + "lost frames have no geometry. The input is a pose CSV or another track layer."})
public final class GisTrackCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(index = "0", paramLabel = "POSES", description = "Pose CSV (frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers) or a track layer")
    Path in;

    @Option(names = "--out", required = true, paramLabel = "LAYER", description = "The track layer to write (.gpkg, .geojson)")
    Path out;

    @Option(names = "--crs", defaultValue = "EPSG:32188", paramLabel = "CRS",
            description = "World CRS of the poses (default: ${DEFAULT-VALUE})")
    String crs;

    @Override
    public Integer call() {
        if (!Files.exists(in)) {
            throw new UserError(in + ": no such file");
        }
        String o = out.getFileName().toString().toLowerCase(Locale.ROOT);
        if (!o.endsWith(".gpkg") && !o.endsWith(".geojson") && !o.endsWith(".json")) {
            throw new UserError("--out " + out + ": a track layer is written as .gpkg or .geojson");
        }
        Crs site = GisCli.crs(crs);
        List<TrackedPose> t;
        try {
            t = TrackLayers.read(in, site);
        } catch (IOException e) {
            throw new UserError(in + ": cannot read: " + UserError.reason(e), e);
        }
        try {
            TrackLayers.write(t, site, out);
        } catch (IllegalArgumentException e) {
            throw new UserError(out + ": " + e.getMessage(), e);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        long tracked = t.stream().filter(TrackedPose::tracked).count();
        PrintWriter p = spec.commandLine().getOut();
        p.printf(Locale.ROOT, "wrote %s: %d frames, %d tracked, %d lost%n", out, t.size(), tracked, t.size() - tracked);
        p.flush();
        return ExitCodes.OK;
    }
}
