package org.indoorar.app.cli.library;

import java.io.IOException;
import java.io.UncheckedIOException;
import org.indoorar.config.library.MarkerLibraryXml;
import picocli.CommandLine.Command;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar library schema}: prints the XSD. */
@Command(name = "schema", mixinStandardHelpOptions = true,
        description = "Print the XML schema (XSD) of the marker library format 2, for other tools and editors.")
public final class LibrarySchemaCommand implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        try {
            spec.commandLine().getOut().print(MarkerLibraryXml.schemaText());
            spec.commandLine().getOut().flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
