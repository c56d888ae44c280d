package org.indoorar.app.cli.library;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Locale;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar library show FILE}. */
@Command(name = "show", mixinStandardHelpOptions = true,
        description = "Print a library's markers as a table: id, link, caption, size, position (E, N, H), normal, up.")
public final class LibraryShowCommand implements Runnable {

    @Parameters(paramLabel = "FILE", description = "A library file (format 2).")
    Path file;

    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        MarkerLibrary lib = Libraries.load(file);
        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "%s: %d marker%s, CRS %s, dictionary %s%n", file, lib.size(), lib.size() == 1 ? "" : "s",
                lib.crs(), lib.dictionary());
        int link = Math.max(4, lib.markers().stream().mapToInt(m -> m.linkId().length()).max().orElse(0));
        int cap = Math.max(7, lib.markers().stream().mapToInt(m -> m.caption().length()).max().orElse(0));
        String fmt = "%4s  %-" + link + "s  %-" + cap + "s  %7s  %13s  %13s  %9s  %-22s  %-22s%n";
        out.printf(Locale.ROOT, fmt, "id", "link", "caption", "size mm", "E", "N", "H", "normal", "up");
        for (MarkerEntry m : lib.markers()) {
            out.printf(Locale.ROOT, fmt, m.markerId(), m.linkId(), m.caption(), fmt(m.sideMm(), 1),
                    fmt(m.location().x(), 3), fmt(m.location().y(), 3), fmt(m.location().z(), 3), vec(m.normal()), vec(m.up()));
        }
        out.flush();
    }

    private static String fmt(double v, int decimals) {
        return String.format(Locale.ROOT, "%." + decimals + "f", v);
    }

    private static String vec(Vec3 v) {
        return String.format(Locale.ROOT, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
    }
}
