package org.indoorar.app.cli.library;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.config.library.Problem;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar library validate FILE...}. */
@Command(name = "validate", mixinStandardHelpOptions = true,
        description = {"Check marker libraries against the schema and their geometry.",
                "",
                "Prints 'FILE: valid' on stdout for each good file, and one line per problem on stderr "
                        + "(file:line:column: marker: what is wrong); exits 2 if any file is invalid."})
public final class LibraryValidateCommand implements Callable<Integer> {

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "Library files (format 2).")
    List<Path> files;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        int bad = 0;
        for (Path f : files) {
            List<Problem> problems = MarkerLibraryXml.validate(f);
            if (problems.isEmpty()) {
                spec.commandLine().getOut().println(f + ": valid");
            } else {
                bad++;
                problems.forEach(p -> spec.commandLine().getErr().println(p));
            }
        }
        spec.commandLine().getOut().flush();
        spec.commandLine().getErr().flush();
        return bad == 0 ? ExitCodes.OK : ExitCodes.BAD_INPUT;
    }
}
