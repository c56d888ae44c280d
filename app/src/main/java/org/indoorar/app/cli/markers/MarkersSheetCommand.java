package org.indoorar.app.cli.markers;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.library.Libraries;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.markers.IdSelection;
import org.indoorar.markers.Paper;
import org.indoorar.markers.sheet.MarkerSheet;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar markers sheet}: the library's markers as a printable PDF. */
@Command(name = "sheet", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Write printable sheets of a library's markers (PDF, vector).",
                "",
                "Each black square is exactly its PatternSideDimension, in a white quiet zone of one cell, with "
                        + "crop marks, an up arrow (the marker's UpDirection is up on the page), its id, LinkID and "
                        + "caption, and the pasting instructions. Small markers share a page. Every page has a "
                        + "100 mm check bar: print at 100 % (\"actual size\") and measure it. A marker too large "
                        + "for the paper is an error naming it and by how much.",
                "",
                "Example:",
                "  indoorar markers sheet --library markers.xml --out sheets.pdf --paper a3 --ids 0,2-5"})
public final class MarkersSheetCommand implements Callable<Integer> {

    @Option(names = "--library", required = true, paramLabel = "FILE", description = "The marker library.")
    Path library;

    @Option(names = "--out", required = true, paramLabel = "PDF", description = "The PDF to write.")
    Path out;

    @Option(names = "--paper", defaultValue = "a4", paramLabel = "P",
            description = "a4, letter or a3 (default ${DEFAULT-VALUE}).")
    String paper;

    @Option(names = "--ids", paramLabel = "LIST", description = "Only these ids, e.g. 3,5-9 (default: all).")
    String ids;

    @Option(names = "--one-per-page", description = "One marker a page even when several would fit.")
    boolean onePerPage;

    @Option(names = "--png", paramLabel = "DIR", description = "Also write one PNG a marker (marker-ID.png) into DIR.")
    Path pngDir;

    @Option(names = "--dpi", defaultValue = "300", paramLabel = "N",
            description = "Resolution of the PNGs, dots per inch (default ${DEFAULT-VALUE}).")
    int dpi;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        Paper p;
        try {
            p = Paper.named(paper);
        } catch (IllegalArgumentException e) {
            throw new UserError("--paper: " + e.getMessage());
        }
        if (!out.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".pdf")) {
            throw new UserError("--out " + out + ": the sheets are written as a .pdf");
        }
        OutputPaths.refuseOverwritingInputs(library, out);
        if (pngDir != null && (dpi < MarkerSheet.MIN_DPI || dpi > MarkerSheet.MAX_DPI)) {
            throw new UserError("--dpi " + dpi + " is out of range " + MarkerSheet.MIN_DPI + " to " + MarkerSheet.MAX_DPI);
        }
        MarkerLibrary lib = Libraries.load(library);
        List<MarkerEntry> chosen = choose(lib);
        MarkerSheet sheet = new MarkerSheet(lib, library, new MarkerSheet.Options(p, onePerPage));
        PrintWriter o = spec.commandLine().getOut();
        try {
            List<MarkerSheet.Placed> placed = sheet.write(chosen, out);
            int pages = placed.stream().mapToInt(MarkerSheet.Placed::page).max().orElse(-1) + 1;
            o.printf(Locale.ROOT, "%s: %d marker%s on %d page%s (%s)%n", out, chosen.size(),
                    chosen.size() == 1 ? "" : "s", pages, pages == 1 ? "" : "s", p.name().toLowerCase(Locale.ROOT));
            for (MarkerSheet.Placed pl : placed) {
                o.printf(Locale.ROOT, "  marker %d: page %d, %.1f mm square%n", pl.markerId(), pl.page() + 1, pl.sideMm());
            }
            if (pngDir != null) {
                Files.createDirectories(pngDir);
                List<Path> pngs = sheet.writePngs(chosen, pngDir, dpi);
                o.printf(Locale.ROOT, "%s: %d PNG%s at %d dpi%n", pngDir, pngs.size(), pngs.size() == 1 ? "" : "s", dpi);
            }
        } catch (IOException e) {
            throw new UserError(out + ": cannot write the sheets: " + UserError.reason(e), e);
        }
        o.println("Print at 100 % (\"actual size\") and check that the bar at the foot of each page measures 100 mm.");
        o.flush();
        return ExitCodes.OK;
    }

    private List<MarkerEntry> choose(MarkerLibrary lib) {
        if (ids == null) {
            if (lib.markers().isEmpty()) {
                throw new UserError(library + ": the library has no markers");
            }
            return lib.markers();
        }
        Set<Integer> want;
        try {
            want = IdSelection.parse(ids);
        } catch (IllegalArgumentException e) {
            throw new UserError("--ids: " + e.getMessage());
        }
        List<MarkerEntry> out = new ArrayList<>();
        List<Integer> missing = new ArrayList<>();
        for (int id : want) {
            lib.byId(id).ifPresentOrElse(out::add, () -> missing.add(id));
        }
        if (!missing.isEmpty()) {
            throw new UserError("--ids: " + library + " has no marker with id " + missing.stream().map(String::valueOf)
                    .reduce((a, b) -> a + ", " + b).orElseThrow());
        }
        return out;
    }
}
