package org.indoorar.app.cli.scene;

import picocli.CommandLine.Command;

/** {@code indoorar model}: tools for 3D models (.glb). */
@Command(name = "model", mixinStandardHelpOptions = true,
        description = "Inspect 3D models (glTF 2.0 binary, .glb) and place them in the world.",
        subcommands = {ModelInfoCommand.class, ModelPlaceCommand.class})
public final class ModelCommand {
}
