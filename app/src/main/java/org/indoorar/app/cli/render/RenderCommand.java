package org.indoorar.app.cli.render;

import static org.indoorar.common.io.OutputPaths.named;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.OpenGlCommand;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.scene.graph.DisplayMode;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.place.Placement;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.scene.render.ModelSnapshot;
import org.indoorar.scene.render.SnapshotRequest;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar render MODEL.glb OUT.png}: a picture of a model from a viewpoint. */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = {"Render a .glb offscreen to a PNG.",
                "",
                "Without --eye or --viewpoint the whole model is framed from the south-west, above. World points "
                        + "are E,N,H: metres in the model's CRS. A placement stored beside the model by "
                        + "'model place' (MODEL.glb.placement) is applied.",
                "",
                "Needs OpenGL: on a machine without a display, run it under Xvfb, for example:",
                "  xvfb-run -a indoorar render campus.glb campus.png --building-names"})
public final class RenderCommand implements Callable<Integer>, OpenGlCommand {

    @Parameters(index = "0", paramLabel = "MODEL.glb", description = "The glTF binary.")
    Path model;

    @Parameters(index = "1", paramLabel = "OUT.png", description = "The image to write (replaced atomically).")
    Path out;

    @Option(names = "--size", paramLabel = "WxH", defaultValue = "800x600", description = "Image size (default ${DEFAULT-VALUE}).")
    String size;

    @Option(names = "--eye", paramLabel = "E,N,H", description = "Viewpoint in the world, metres.")
    String eye;

    @Option(names = "--look-at", paramLabel = "E,N,H", description = "Point looked at (default: the model's centre).")
    String lookAt;

    @Option(names = "--fov", paramLabel = "DEG", defaultValue = "50", description = "Vertical field of view (default ${DEFAULT-VALUE}).")
    double fov;

    @Option(names = "--mode", paramLabel = "MODE", defaultValue = "solid",
            description = "solid, wireframe or points (default ${DEFAULT-VALUE}).")
    String mode;

    @Option(names = "--transparency", paramLabel = "T", defaultValue = "0",
            description = "0 opaque .. 1 invisible (default ${DEFAULT-VALUE}).")
    double transparency;

    @Option(names = "--unlit", description = "Flat colours, lights off.")
    boolean unlit;

    @Option(names = "--viewpoint", paramLabel = "NAME",
            description = "Render from one of the model's viewpoints (a VRML Viewpoint's DEF name or description), "
                    + "with its field of view; 'model info' lists them.")
    String viewpoint;

    @Option(names = "--building-names", description = "Show each building's name above its roof (GIS campus models).")
    boolean buildingNames;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (!Files.isRegularFile(model)) {
            throw new UserError(model + ": no such file");
        }
        OutputPaths.refuseOverwritingInputs(List.of(named("MODEL.glb", model), named("placement", Placement.fileFor(model))),
                List.of(named("OUT.png", out)));
        SnapshotRequest req;
        try {
            int[] wh = Sizes.parse("--size", size, "800x600");
            DisplayMode m = switch (mode.toLowerCase(Locale.ROOT)) {
                case "solid" -> DisplayMode.SOLID;
                case "wireframe" -> DisplayMode.WIREFRAME;
                case "points", "point-cloud" -> DisplayMode.POINT_CLOUD;
                default -> throw new IllegalArgumentException("--mode: expected solid, wireframe or points, got '" + mode + "'");
            };
            DisplayStyle style = new DisplayStyle(m, transparency, !unlit, 3);
            req = new SnapshotRequest(wh[0], wh[1], point("--eye", eye), point("--look-at", lookAt), fov, style,
                    viewpoint, buildingNames);
        } catch (IllegalArgumentException e) {
            throw new UserError(e.getMessage(), e);
        }
        BufferedImage img;
        try {
            Path placement = Placement.fileFor(model);
            if (Files.isRegularFile(placement)) {
                spec.commandLine().getErr().println("placing the model in the world with " + placement
                        + " (written by 'model place'; delete it to render the model as it is)");
            }
            spec.commandLine().getErr().println("rendering " + model + " at " + req.width() + "x" + req.height() + " ...");
            img = ModelSnapshot.render(model, req);
        } catch (IOException e) {
            throw new UserError(e.getMessage(), e);
        } catch (GlUnavailableException e) {
            spec.commandLine().getErr().println(spec.qualifiedName() + ": " + e.getMessage() + " (" + glHint() + ")");
            return ExitCodes.INTERNAL;
        }
        try {
            ModelSnapshot.writePng(img, out);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        PrintWriter o = spec.commandLine().getOut();
        o.println("wrote " + out + " (" + img.getWidth() + "x" + img.getHeight() + ")");
        o.flush();
        return ExitCodes.OK;
    }

    /** What to do when no OpenGL context can be made: it depends on whether a display is named. */
    static String glHint() {
        String display = System.getenv("DISPLAY");
        if (display == null || display.isBlank()) {
            return "there is no display: run it under Xvfb, e.g. xvfb-run -a indoorar render ...";
        }
        return "DISPLAY=" + display + " gave no OpenGL context: is its X server running? Without one, run it "
                + "under Xvfb, e.g. xvfb-run -a indoorar render ...";
    }

    static Vec3 point(String option, String text) {
        if (text == null) {
            return null;
        }
        String[] p = text.split(",");
        try {
            if (p.length == 3) {
                return new Vec3(Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()), Double.parseDouble(p[2].trim()));
            }
        } catch (NumberFormatException e) {
            // fall through
        }
        throw new IllegalArgumentException(option + ": expected E,N,H in metres, got '" + text + "'");
    }
}
