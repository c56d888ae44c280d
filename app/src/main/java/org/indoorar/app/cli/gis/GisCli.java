package org.indoorar.app.cli.gis;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.crs.CrsTransform;
import org.indoorar.gis.layer.LayerIssue;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.Site;
import org.indoorar.gis.model.SiteLoader;

/** What the gis commands share: loading a site with user errors, printing issues. */
final class GisCli {

    private GisCli() {
    }

    static Crs crs(String name) {
        try {
            Crs c = Crs.parse(name);
            CrsTransform.requireKnown(c);
            return c;
        } catch (IllegalArgumentException e) {
            throw new UserError("--crs: " + e.getMessage());
        }
    }

    static Site load(List<Path> files, Crs crs, BuildingOptions options) {
        for (Path f : files) {
            if (!Files.exists(f)) {
                throw new UserError(f + ": no such file");
            }
        }
        try {
            return SiteLoader.load(files, crs, options);
        } catch (NoSuchFileException e) {
            throw new UserError(e.getFile() + ": no such file", e);
        } catch (IOException e) {
            throw new UserError("cannot read: " + UserError.reason(e), e);
        }
    }

    static void printIssues(List<LayerIssue> issues, PrintWriter err) {
        for (LayerIssue i : issues) {
            err.println("warning: " + i);
        }
        err.flush();
    }
}
