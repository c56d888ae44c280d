package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.route.Route;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar route --from E,N,H (--to-exit | --to NAME)}. */
@Command(name = "route", mixinStandardHelpOptions = true,
        description = {"The shortest route to the closest exit or to a destination.",
                "",
                "Over the navigation graph, from a world point: the polyline of world points, one E,N,H a line, "
                        + "and its length in metres.",
                "",
                "The start joins the graph on its own floor, at the closest point of the closest path."})
public final class RouteCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Option(names = "--from", required = true, paramLabel = "E,N,H", converter = Vec3Converter.class,
            description = "The start (world metres)")
    Vec3 from;

    static final class Target {
        @Option(names = "--to-exit", required = true, description = "To the closest exit")
        boolean exit;

        @Option(names = "--to", required = true, paramLabel = "NAME", description = "To a destination (its name, e.g. a room's)")
        String name;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Target target;

    @Override
    public Integer call() {
        Route r;
        try (FacilityDatabase d = db.open()) {
            r = target.exit ? d.routeToExit(from) : d.routeTo(from, target.name);
        }
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "route to %s: %.2f m, %d points (via %s)%n", r.destination(), r.lengthM(), r.points().size(),
                String.join(" ", r.nodeIds()));
        for (Vec3 p : r.points()) {
            out.printf(Locale.ROOT, "%.3f,%.3f,%.3f%n", p.x(), p.y(), p.z());
        }
        out.flush();
        return ExitCodes.OK;
    }
}
