package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar inspect defect --element ID --at E,N,H --severity S --text T}. */
@Command(name = "defect", mixinStandardHelpOptions = true,
        description = "Record a defect of an element at a world point (E,N,H in metres, the site's CRS), now.")
public final class InspectDefectCommand implements Callable<Integer> {

    enum Severity { low, medium, high }

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Option(names = "--element", required = true, paramLabel = "ID", description = "The element with the defect")
    String element;

    @Option(names = "--at", required = true, paramLabel = "E,N,H", converter = Vec3Converter.class,
            description = "Where the defect is (world metres)")
    Vec3 at;

    @Option(names = "--severity", required = true, paramLabel = "low|medium|high", description = "low, medium or high")
    Severity severity;

    @Option(names = "--text", required = true, paramLabel = "T", description = "What is wrong")
    String text;

    @Option(names = "--author", paramLabel = "NAME", description = "Who found it (default: the login name)")
    String author;

    @Override
    public Integer call() {
        try (FacilityDatabase d = db.open()) {
            Records.Defect x = d.addDefect(element, at, severity.name(), text,
                    author != null ? author : System.getProperty("user.name"));
            PrintWriter out = spec.commandLine().getOut();
            out.printf(Locale.ROOT, "defect %d of %s [%s] at %.3f,%.3f,%.3f by %s at %s%n", x.id(), x.elementId(),
                    x.severity(), x.point().x(), x.point().y(), x.point().z(), x.author(), x.at());
            out.flush();
        }
        return ExitCodes.OK;
    }
}
