package org.indoorar.app.cli.gis;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.extrude.Campus;
import org.indoorar.gis.extrude.CampusGlb;
import org.indoorar.gis.extrude.ExtrudedBuilding;
import org.indoorar.gis.extrude.Extruder;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.HeightSource;
import org.indoorar.gis.model.Site;
import org.indoorar.gis.model.SiteLayers;
import org.indoorar.gltf.Origin;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar gis extrude FILE... --out campus.glb}: buildings to closed meshes in one .glb. */
@Command(name = "extrude", mixinStandardHelpOptions = true,
        description = {"Extrude buildings to closed 3D meshes and write one .glb.",
                "",
                "Walls, roof and floor at each building's base level; blocks laid on the ground; point objects "
                        + "placed. A building's height comes from --height-attr, else from --levels-attr times "
                        + "--floor-height, else it is --default-height. Positions are relative to a site origin "
                        + "recorded in double precision with the site CRS.",
                "",
                "Example:",
                "  indoorar gis extrude buildings.gpkg --out campus.glb"})
public final class GisExtrudeCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "GIS files (.gpkg, .geojson)")
    List<Path> files;

    @Option(names = "--out", required = true, paramLabel = "GLB", description = "The .glb to write")
    Path out;

    @Option(names = "--height-attr", defaultValue = "height", paramLabel = "A",
            description = "Attribute with the height above the base level, metres (default: ${DEFAULT-VALUE})")
    String heightAttr;

    @Option(names = "--base-attr", defaultValue = "min_height", paramLabel = "B",
            description = "Attribute with the base level, metres (default: ${DEFAULT-VALUE})")
    String baseAttr;

    @Option(names = "--levels-attr", defaultValue = "building:levels", paramLabel = "L",
            description = "Attribute with the number of storeys, used when there is no height (default: ${DEFAULT-VALUE})")
    String levelsAttr;

    @Option(names = "--floor-height", defaultValue = "3.5", paramLabel = "M",
            description = "Metres per storey (default: ${DEFAULT-VALUE})")
    double floorHeight;

    @Option(names = "--default-height", defaultValue = "10", paramLabel = "H",
            description = "Height when no attribute gives one, metres (default: ${DEFAULT-VALUE})")
    double defaultHeight;

    @Option(names = "--crs", defaultValue = "EPSG:32188", paramLabel = "CRS",
            description = "Site CRS (default: ${DEFAULT-VALUE}, NAD83 / MTM zone 8)")
    String crs;

    @Override
    public Integer call() {
        if (!(defaultHeight > 0 && defaultHeight <= BuildingOptions.MAX_HEIGHT)
                || !(floorHeight > 0 && floorHeight <= BuildingOptions.MAX_FLOOR_HEIGHT)) {
            throw new UserError(String.format(Locale.ROOT,
                    "--default-height must be > 0 and <= %.0f metres, --floor-height > 0 and <= %.0f metres",
                    BuildingOptions.MAX_HEIGHT, BuildingOptions.MAX_FLOOR_HEIGHT));
        }
        if (!out.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".glb")) {
            throw new UserError("--out " + out + ": the output is a binary glTF and must end in .glb");
        }
        Crs site = GisCli.crs(crs);
        BuildingOptions options = BuildingOptions.DEFAULTS.withHeightAttribute(heightAttr).withBaseAttribute(baseAttr)
                .withLevels(levelsAttr, floorHeight).withDefaultHeight(defaultHeight);
        PrintWriter err = spec.commandLine().getErr();
        Site s = GisCli.load(files, site, options);
        GisCli.printIssues(s.issues(), err);
        if (s.buildings().isEmpty() && s.blocks().isEmpty() && s.points().isEmpty()) {
            throw new UserError("nothing to extrude: no building, block or point layer in " + files);
        }
        List<ExtrudedBuilding> extruded = s.buildings().stream().map(Extruder::extrude).toList();
        Campus campus = new Campus(site, extruded, s.blocks(), s.points());
        Origin origin = CampusGlb.siteOrigin(campus);
        try {
            CampusGlb.write(campus, origin, out);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        Map<HeightSource, Long> hs = SiteLayers.heightSources(s.buildings());
        PrintWriter o = spec.commandLine().getOut();
        o.printf(Locale.ROOT, "wrote %s: %d buildings (%d triangles), %d ground polygons, %d point objects%n",
                out, extruded.size(), campus.triangleCount(), s.blocks().size(), s.points().size());
        o.printf(Locale.ROOT, "heights: %d from '%s', %d from '%s' x %.2f m, %d default %.2f m%n",
                hs.getOrDefault(HeightSource.ATTRIBUTE, 0L), heightAttr, hs.getOrDefault(HeightSource.LEVELS, 0L),
                levelsAttr, floorHeight, hs.getOrDefault(HeightSource.DEFAULT, 0L), defaultHeight);
        o.printf(Locale.ROOT, "site origin: E %.3f N %.3f H %.3f (%s); glTF x = E - E0, y = H - H0, z = -(N - N0)%n",
                origin.easting(), origin.northing(), origin.height(), site);
        o.flush();
        return ExitCodes.OK;
    }
}
