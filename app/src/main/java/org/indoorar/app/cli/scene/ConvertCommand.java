package org.indoorar.app.cli.scene;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.vrml.ConversionReport;
import org.indoorar.scene.vrml.ConvertOptions;
import org.indoorar.scene.vrml.VrmlToGltf;
import org.indoorar.scene.vrml.VrmlWarning;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar convert IN.wrl OUT.glb}: VRML97 to glTF 2.0 binary. */
@Command(name = "convert", mixinStandardHelpOptions = true,
        description = {"Convert a VRML97 file (.wrl, '#VRML V2.0 utf8') to glTF 2.0 binary (.glb).",
                "",
                "DEF names become glTF node names (the element ids) and Viewpoints become cameras. Inline files "
                        + "and textures are read relative to the file naming them, and only from the folder of "
                        + "IN.wrl (and its subfolders) or an --allow-root folder: an absolute path, a '../' out of "
                        + "it or a file: URL elsewhere is refused with a warning and left out. What cannot be "
                        + "converted (Script, EXTERNPROTO, ROUTE, Text...) is listed as warnings on stderr. A bad "
                        + "file exits 2 with the file, line and column of what is wrong; so does one past the "
                        + "converter's limits (200 deep, 1,000,000 nodes, 1,000 Inline files, 10,000,000 vertices, "
                        + "4096 x 4096 texture pixels, 256 MiB a file)."})
public final class ConvertCommand implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "IN.wrl", description = "The VRML97 file.")
    Path in;

    @Parameters(index = "1", paramLabel = "OUT.glb", description = "The glTF binary to write (replaced atomically).")
    Path out;

    @Option(names = "--origin", paramLabel = "X,Y,Z", converter = Vec3Converter.class,
            description = {"Model-frame point (metres) subtracted before coordinates become floats.",
                    "Default: 0,0,0, or the floor of the bounding box's corner when the model lies farther than "
                            + "20 km from its origin (world coordinates)."})
    Vec3 origin;

    @Option(names = "--crs", paramLabel = "CRS", description = "World CRS recorded beside the origin, e.g. EPSG:32188.")
    String crs;

    @Option(names = "--no-inline", description = "Do not read Inline files.")
    boolean noInline;

    @Option(names = "--allow-root", paramLabel = "DIR", description = {"Also read Inline and texture files under DIR "
            + "(repeatable). Default: only the folder of IN.wrl."})
    List<Path> allowRoots = new ArrayList<>();

    @Option(names = {"-q", "--quiet"}, description = "Do not print warnings.")
    boolean quiet;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (!Files.isRegularFile(in)) {
            throw new UserError(in + ": no such file");
        }
        org.indoorar.common.io.OutputPaths.refuseOverwritingInputs(in, out);
        for (Path root : allowRoots) {
            if (!Files.isDirectory(root)) {
                throw new UserError("--allow-root " + root + ": not a folder");
            }
        }
        PrintWriter err = spec.commandLine().getErr();
        long t0 = System.nanoTime();
        ConversionReport r = VrmlToGltf.convert(in, out, new ConvertOptions(Vec3Converter.array(origin), crs,
                !noInline).withAllowedRoots(allowRoots));
        if (!quiet) {
            for (VrmlWarning w : r.warnings()) {
                err.println("warning: " + w);
            }
        }
        double s = (System.nanoTime() - t0) / 1e9;
        PrintWriter o = spec.commandLine().getOut();
        o.printf("%s: %d triangles, %d line segments, %d points, %d shapes%s, %d named nodes, origin %s,%s,%s (%.2f s)%n",
                out, r.triangles(), r.segments(), r.points(), r.shapes(),
                r.texts() == 0 ? "" : " (" + r.texts() + (r.texts() == 1 ? " text)" : " texts)"), r.namedNodes().size(),
                plain(r.origin()[0]), plain(r.origin()[1]), plain(r.origin()[2]), s);
        o.flush();
        err.flush();
        return ExitCodes.OK;
    }

    static String plain(double d) {
        return d == Math.rint(d) && Math.abs(d) < 1e15 ? Long.toString((long) d) : Double.toString(d);
    }
}
