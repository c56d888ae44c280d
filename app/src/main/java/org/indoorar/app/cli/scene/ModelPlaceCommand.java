package org.indoorar.app.cli.scene;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.place.Placement;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar model place FILE --model-a --model-b --world-a --world-b [--z-up]}. */
@Command(name = "place", mixinStandardHelpOptions = true,
        description = {"Place a CAD model in the world from two diagonal points.",
                "",
                "From two diagonally opposite points, known in the model's frame and in the world, computes the "
                        + "rotation about the vertical, the uniform scale and the translation, and stores them "
                        + "beside the model as FILE.placement; 'render' and the scene graph apply it when they "
                        + "load the model. Delete that file to undo the placement.",
                "",
                "Example:",
                "  indoorar model place floor7.glb --model-a 0,0,0 --model-b 40,0,-25 \\",
                "      --world-a 298700,5039500,70 --world-b 298740,5039525,70"})
public final class ModelPlaceCommand implements Callable<Integer> {

    @Parameters(paramLabel = "FILE", description = "The model (.glb or .wrl).")
    Path model;

    @Option(names = "--model-a", required = true, converter = Vec3Converter.class, paramLabel = "X,Y,Z",
            description = "First point in the model's own frame (model units).")
    Vec3 modelA;

    @Option(names = "--model-b", required = true, converter = Vec3Converter.class, paramLabel = "X,Y,Z",
            description = "The diagonally opposite point in the model's frame.")
    Vec3 modelB;

    @Option(names = "--world-a", required = true, converter = Vec3Converter.class, paramLabel = "E,N,H",
            description = "World position of the first point (metres, the library's CRS).")
    Vec3 worldA;

    @Option(names = "--world-b", required = true, converter = Vec3Converter.class, paramLabel = "E,N,H",
            description = "World position of the second point.")
    Vec3 worldB;

    @Option(names = "--z-up", description = "The model's up axis is z (as 3D Studio Max exports); default y.")
    boolean zUp;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (!Files.isRegularFile(model)) {
            throw new UserError(model + ": no such file");
        }
        double[] ma = Vec3Converter.array(modelA);
        double[] mb = Vec3Converter.array(modelB);
        double[] wb = Vec3Converter.array(worldB);
        Placement p;
        try {
            p = Placement.fromTwoPoints(ma, mb, Vec3Converter.array(worldA), wb, zUp);
        } catch (IllegalArgumentException e) {
            throw new UserError(e.getMessage(), e);
        }
        try {
            p.save(model);
        } catch (IOException e) {
            throw new UserError(Placement.fileFor(model) + ": cannot write: " + UserError.reason(e), e);
        }
        PrintWriter o = spec.commandLine().getOut();
        o.println(String.format(Locale.ROOT, "rotation %.6f deg, scale %.9f, translation E %.4f N %.4f H %.4f%s",
                Math.toDegrees(p.alpha()), p.scale(), p.easting(), p.northing(), p.height(), zUp ? " (z-up)" : ""));
        o.println(String.format(Locale.ROOT, "height residual at B: %.4f m", p.heightResidual(mb, wb)));
        o.println("written: " + Placement.fileFor(model));
        o.flush();
        return ExitCodes.OK;
    }
}
