package org.indoorar.app.cli.gis;

import picocli.CommandLine.Command;

/** {@code indoorar gis}: GIS layers (buildings, blocks, point objects), extrusion to 3D, maps. */
@Command(name = "gis", mixinStandardHelpOptions = true,
        description = "Inspect, convert, extrude and map GIS layers (GeoPackage, GeoJSON).",
        subcommands = {GisInfoCommand.class, GisExtrudeCommand.class, GisMapCommand.class, GisConvertCommand.class,
                GisTrackCommand.class})
public final class GisCommand {
}
