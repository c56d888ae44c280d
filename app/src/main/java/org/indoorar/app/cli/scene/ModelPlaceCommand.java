package org.indoorar.app.cli.scene;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.scene.place.Placement;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar model place FILE --model-a --model-b --world-a --world-b [--z-up]}. */
@Command(name = "place", header = "Place a CAD model in the world from two diagonal points.", mixinStandardHelpOptions = true,
        description = {"Place a CAD model in the world from two diagonal points known in the model's frame",
                "and in the world: computes the rotation about the vertical, the uniform scale and the",
                "translation, and stores them beside the model as FILE.placement."})
public final class ModelPlaceCommand implements Callable<Integer> {

    @Parameters(paramLabel = "FILE", description = "The model (.glb or .wrl).")
    Path model;

    @Option(names = "--model-a", required = true, split = ",", paramLabel = "X,Y,Z",
            description = "First point in the model's own frame (model units).")
    double[] modelA;

    @Option(names = "--model-b", required = true, split = ",", paramLabel = "X,Y,Z",
            description = "The diagonally opposite point in the model's frame.")
    double[] modelB;

    @Option(names = "--world-a", required = true, split = ",", paramLabel = "E,N,H",
            description = "World position of the first point (metres, the library's CRS).")
    double[] worldA;

    @Option(names = "--world-b", required = true, split = ",", paramLabel = "E,N,H",
            description = "World position of the second point.")
    double[] worldB;

    @Option(names = "--z-up", description = "The model's up axis is z (as 3D Studio Max exports); default y.")
    boolean zUp;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (!Files.isRegularFile(model)) {
            throw new UserError(model + ": no such file");
        }
        for (double[] v : new double[][] {modelA, modelB, worldA, worldB}) {
            if (v.length != 3) {
                throw new UserError("each point needs three numbers, got " + v.length);
            }
        }
        Placement p;
        try {
            p = Placement.fromTwoPoints(modelA, modelB, worldA, worldB, zUp);
        } catch (IllegalArgumentException e) {
            throw new UserError(e.getMessage(), e);
        }
        p.save(model);
        PrintWriter o = spec.commandLine().getOut();
        o.println(String.format(Locale.ROOT, "rotation %.6f deg, scale %.9f, translation E %.4f N %.4f H %.4f%s",
                Math.toDegrees(p.alpha()), p.scale(), p.easting(), p.northing(), p.height(), zUp ? " (z-up)" : ""));
        o.println(String.format(Locale.ROOT, "height residual at B: %.4f m", p.heightResidual(modelB, worldB)));
        o.println("written: " + Placement.fileFor(model));
        o.flush();
        return ExitCodes.OK;
    }
}
