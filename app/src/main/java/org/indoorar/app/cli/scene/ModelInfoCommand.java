package org.indoorar.app.cli.scene;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.common.geom.Vec3;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.Origin;
import org.indoorar.scene.place.Placement;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar model info FILE.glb}: named nodes, triangle count, bounds. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = {"Print a .glb's origin, triangle count, bounds, viewpoints and named nodes.",
                "",
                "The bounds are given site-local and in the world; the viewpoints are those that "
                        + "'render --viewpoint' takes; the named nodes (the element ids) are listed one per line. "
                        + "A placement stored beside the model by 'model place' is shown too."})
public final class ModelInfoCommand implements Callable<Integer> {

    @Parameters(paramLabel = "FILE.glb", description = "The glTF binary.")
    Path file;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (!Files.isRegularFile(file)) {
            throw new UserError(file + ": no such file");
        }
        GlbFile g;
        try {
            g = GlbFile.read(file); // a file that is not a valid .glb is a GltfException: bad input, exit 2
        } catch (IOException e) {
            throw new UserError(file + ": cannot be read: " + e.getMessage(), e);
        }
        PrintWriter o = spec.commandLine().getOut();
        Origin or = g.origin();
        o.println("file: " + file);
        o.println("origin: E " + ConvertCommand.plain(or.easting()) + ", N " + ConvertCommand.plain(or.northing())
                + ", H " + ConvertCommand.plain(or.height()) + (or.crs() == null ? "" : " (" + or.crs() + ")"));
        o.println("triangles: " + g.triangleCount());
        if (g.min() == null) {
            o.println("bounds: none (no geometry)");
        } else {
            double[] a = {g.min()[0] + 0.0, g.min()[1] + 0.0, g.min()[2] + 0.0}; // + 0.0: no "-0.000"
            double[] b = {g.max()[0] + 0.0, g.max()[1] + 0.0, g.max()[2] + 0.0};
            o.println(String.format(Locale.ROOT, "bounds (site, m): x %.3f .. %.3f, y %.3f .. %.3f, z %.3f .. %.3f",
                    a[0], b[0], a[1], b[1], a[2], b[2]));
            // the world box of the site box: the low corner is (min x, min y, max z) in y-up
            Vec3 lo = or.siteFrame().yUpToWorld(a[0], a[1], b[2]);
            Vec3 hi = or.siteFrame().yUpToWorld(b[0], b[1], a[2]);
            o.println(String.format(Locale.ROOT, "bounds (world, m): E %.3f .. %.3f, N %.3f .. %.3f, H %.3f .. %.3f",
                    lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z()));
        }
        java.util.List<GlbFile.CameraNode> cams = g.cameras();
        o.println("viewpoints: " + cams.size() + (cams.isEmpty() ? "" : " (render --viewpoint NAME)"));
        for (GlbFile.CameraNode c : cams) {
            double[] p = c.position();
            // the camera looks down its local -Z: the world heading of that axis, clockwise from north
            double[] q = c.rotation();
            double fx = -(2 * (q[0] * q[2] + q[1] * q[3]));
            double fz = -(1 - 2 * (q[0] * q[0] + q[1] * q[1]));
            double heading = (Math.toDegrees(Math.atan2(fx, -fz)) + 360) % 360;
            Vec3 at = or.siteFrame().yUpToWorld(p[0], p[1], p[2]);
            o.println(String.format(Locale.ROOT, "  %s: at E %.3f, N %.3f, H %.3f, heading %.1f deg, field of view %.1f deg",
                    c.name() == null ? "(unnamed)" : c.name(), at.x(), at.y(), at.z(), heading, Math.toDegrees(c.yfov())));
        }
        Placement placement;
        try {
            placement = Placement.load(file);
        } catch (IOException e) {
            throw new UserError(e.getMessage(), e);
        }
        if (placement == null) {
            o.println("placement: none");
        } else {
            o.println(String.format(Locale.ROOT, "placement: %s (rotation %.4f deg, scale %.6f, translation E %.3f "
                    + "N %.3f H %.3f%s), applied by render and the scene graph; the bounds above are without it",
                    Placement.fileFor(file).getFileName(), Math.toDegrees(placement.alpha()), placement.scale(),
                    placement.easting(), placement.northing(), placement.height(), placement.zUp() ? ", z up" : ""));
            if (g.min() != null && !placement.zUp()) {
                // the model's box through the placement (a y-up model): the world box of its eight corners
                double[] lo = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
                double[] hi = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
                for (int c = 0; c < 8; c++) {
                    Vec3 m = or.siteFrame().yUpToWorld((c & 1) == 0 ? g.min()[0] : g.max()[0],
                            (c & 2) == 0 ? g.min()[1] : g.max()[1], (c & 4) == 0 ? g.min()[2] : g.max()[2]);
                    double[] w = placement.toWorld(m.x(), m.z(), -m.y());
                    for (int i = 0; i < 3; i++) {
                        lo[i] = Math.min(lo[i], w[i]);
                        hi[i] = Math.max(hi[i], w[i]);
                    }
                }
                o.println(String.format(Locale.ROOT, "bounds (placed, world, m): E %.3f .. %.3f, N %.3f .. %.3f, "
                        + "H %.3f .. %.3f", lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]));
            }
        }
        o.println("named nodes: " + g.namedNodes().size());
        for (String n : g.namedNodes()) {
            o.println("  " + n);
        }
        o.flush();
        return ExitCodes.OK;
    }
}
