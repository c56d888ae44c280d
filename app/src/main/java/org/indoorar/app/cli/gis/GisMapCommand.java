package org.indoorar.app.cli.gis;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.map.MapOrientation;
import org.indoorar.gis.map.MapRenderer;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapScenes;
import org.indoorar.gis.map.MapView;
import org.indoorar.gis.map.UserLocation;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.Site;
import org.indoorar.gis.track.TrackLayers;
import org.indoorar.common.pose.TrackedPose;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar gis map FILE... --out map.png}: a 2D map of the layers, with a track. */
@Command(name = "map", mixinStandardHelpOptions = true,
        description = {"Draw a 2D map of GIS layers to a PNG.",
                "",
                "Buildings, blocks, point objects, floor plans, a scale bar and a north arrow; with --track, the "
                        + "walk's trail and the user at its last tracked frame with a heading arrow. The map is "
                        + "drawn offscreen: no display is needed.",
                "",
                "Example:",
                "  indoorar gis map buildings.gpkg --track walk.csv --out map.png"})
public final class GisMapCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "GIS files (.gpkg, .geojson)")
    List<Path> files;

    @Option(names = "--out", required = true, paramLabel = "PNG", description = "The PNG to write")
    Path out;

    @Option(names = "--track", paramLabel = "TRACK",
            description = "A walk: a pose CSV (frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers) or a track layer (.gpkg, .geojson)")
    Path track;

    @Option(names = "--size", defaultValue = "1600x1200", paramLabel = "WxH",
            description = "Image size in pixels (default: ${DEFAULT-VALUE})")
    String size;

    @Option(names = "--follow", description = "Centre the map on the user at --scale (\"central points on map\") instead of fitting everything")
    boolean follow;

    @Option(names = "--heading-up", description = "Turn the map with the user's heading (egocentric); default north up")
    boolean headingUp;

    @Option(names = "--scale", defaultValue = "0.25", paramLabel = "M",
            description = "Metres per pixel with --follow (default: ${DEFAULT-VALUE})")
    double scale;

    @Option(names = "--crs", defaultValue = "EPSG:32188", paramLabel = "CRS",
            description = "Site CRS (default: ${DEFAULT-VALUE}); pose CSVs are in it")
    String crs;

    @Override
    public Integer call() {
        int[] wh = Sizes.parse("--size", size, "1600x1200");
        if (!out.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            throw new UserError("--out " + out + ": the map is written as a .png");
        }
        if (!(scale > 0)) {
            throw new UserError("--scale must be > 0 metres per pixel");
        }
        Crs site = GisCli.crs(crs);
        PrintWriter err = spec.commandLine().getErr();
        Site s = GisCli.load(files, site, BuildingOptions.DEFAULTS);
        GisCli.printIssues(s.issues(), err);
        MapScene scene = MapScenes.campus(s);
        UserLocation user = null;
        if (track != null) {
            if (!Files.exists(track)) {
                throw new UserError(track + ": no such file");
            }
            List<TrackedPose> t;
            try {
                t = TrackLayers.read(track, site);
            } catch (IOException e) {
                throw new UserError(track + ": cannot read: " + UserError.reason(e), e);
            }
            scene = scene.withTrail(TrackLayers.trail(t));
            for (int i = t.size() - 1; i >= 0; i--) {
                if (t.get(i).tracked()) {
                    user = UserLocation.of(t.get(i));
                    break;
                }
            }
            if (user != null) {
                scene = scene.withUser(user);
            }
        }
        MapOrientation orientation = headingUp ? MapOrientation.HEADING_UP : MapOrientation.NORTH_UP;
        MapView view;
        if (follow) {
            if (user == null) {
                throw new UserError("--follow needs a --track with at least one tracked frame");
            }
            view = MapView.following(user, orientation, scale, wh[0], wh[1]);
        } else {
            if (scene.bounds().isNull()) {
                throw new UserError("nothing to draw: the layers have no geometry");
            }
            double rot = headingUp && user != null && Double.isFinite(user.headingDeg()) ? user.headingDeg() : 0;
            view = MapView.fit(scene.bounds(), wh[0], wh[1], 40, rot);
        }
        BufferedImage img = MapRenderer.renderImage(scene, view);
        try {
            MapRenderer.writePng(img, out);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        PrintWriter o = spec.commandLine().getOut();
        o.printf(Locale.ROOT, "wrote %s: %dx%d px, %.3f m/px, %s, %d buildings%s%n", out, wh[0], wh[1],
                view.metresPerPixel(), orientation == MapOrientation.HEADING_UP ? "heading up" : "north up",
                s.buildings().size(), track == null ? "" : ", track of " + scene.trail().stream().mapToInt(a -> a.length / 2).sum()
                        + " tracked frames");
        o.flush();
        return ExitCodes.OK;
    }
}
