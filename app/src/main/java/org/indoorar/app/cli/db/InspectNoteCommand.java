package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar inspect note --element ID --text T}. */
@Command(name = "note", mixinStandardHelpOptions = true,
        description = "Record an inspection of an element, now, with a note.")
public final class InspectNoteCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Option(names = "--element", required = true, paramLabel = "ID", description = "The element inspected")
    String element;

    @Option(names = "--text", required = true, paramLabel = "T", description = "The note")
    String text;

    @Option(names = "--inspector", paramLabel = "NAME", description = "Who inspected (default: the login name)")
    String inspector;

    @Override
    public Integer call() {
        try (FacilityDatabase d = db.open()) {
            Records.Inspection i = d.addInspection(element, inspector != null ? inspector : System.getProperty("user.name"), text);
            PrintWriter out = spec.commandLine().getOut();
            out.println("inspection " + i.id() + " of " + i.elementId() + " by " + i.inspector() + " at " + i.at());
            out.flush();
        }
        return ExitCodes.OK;
    }
}
