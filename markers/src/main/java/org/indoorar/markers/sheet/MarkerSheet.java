package org.indoorar.markers.sheet;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.awt.image.BufferedImage;
import javax.imageio.ImageIO;
import org.apache.pdfbox.pdmodel.PDDocument;
import org.apache.pdfbox.rendering.ImageType;
import org.apache.pdfbox.rendering.PDFRenderer;
import org.apache.pdfbox.pdmodel.PDPage;
import org.apache.pdfbox.pdmodel.PDPageContentStream;
import org.apache.pdfbox.pdmodel.common.PDRectangle;
import org.apache.pdfbox.pdmodel.font.PDFont;
import org.apache.pdfbox.pdmodel.font.PDType1Font;
import org.apache.pdfbox.pdmodel.font.Standard14Fonts;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.markers.ArucoCells;
import org.indoorar.markers.Paper;

/**
 * Printable marker sheets: every marker of a library at the exact size of its black square
 * (PatternSideDimension), as vector graphics (one filled path of its black cells, from the tracker's
 * ArUco dictionary), in a white quiet zone, with crop marks, an up arrow outside the quiet zone, its
 * id, LinkID and caption and the pasting instructions; every page carries a 100 mm check bar and the
 * note to print at actual size.
 *
 * <p>Layout: the page has a margin of {@link #MARGIN_MM} and a footer of {@link #FOOTER_MM}; markers
 * are placed in rows, as many on a page as fit (a large marker fills a page alone), or one a page.
 * The marker's UpDirection is up on the page: the printed row 0 of the pattern is at the top.
 */
public final class MarkerSheet {

    /** The page margin on every side, millimetres (what office printers leave unprinted, with room). */
    public static final double MARGIN_MM = 8;
    /** The footer: the check bar and the printing note, millimetres. */
    public static final double FOOTER_MM = 22;
    /** The smallest quiet zone, millimetres; it is at least one cell. */
    public static final double MIN_QUIET_MM = 3;
    /** From the cut line to the start of a crop mark, and the mark's length, millimetres. */
    public static final double CROP_GAP_MM = 2;
    public static final double CROP_LENGTH_MM = 5;
    /** The band above the crop marks for the up arrow, millimetres. */
    public static final double ARROW_BAND_MM = 13;
    /** The narrowest label column under a marker, millimetres. */
    public static final double MIN_TEXT_WIDTH_MM = 72;
    /** The space between two markers on a page, millimetres. */
    public static final double GAP_MM = 6;
    /** The printing note on every page. */
    public static final String PRINT_NOTE = "Print at 100 % (\"actual size\"; switch off \"fit to page\"). "
            + "After printing, this bar must measure 100 mm and each black square its stated side.";

    static final double PT_PER_MM = 72.0 / 25.4;

    /**
     * How to lay out the sheets.
     *
     * @param paper      the paper size (portrait)
     * @param onePerPage one marker a page even when several would fit
     */
    public record Options(Paper paper, boolean onePerPage) {
    }

    /**
     * Where a marker went: its page (0-based) and the lower-left corner of its black square on the
     * page, millimetres from the page's lower-left corner.
     */
    public record Placed(int markerId, int page, double xMm, double yMm, double sideMm) {
    }

    /** A laid-out marker: its block's size and the text under it. */
    private record Block(MarkerEntry marker, double quietMm, double widthMm, double heightMm, List<Line> lines) {
        double cutMm() {
            return marker.sideMm() + 2 * quietMm;
        }
    }

    private record Line(String text, PDFont font, double sizePt) {
        double heightMm() {
            return sizePt * 1.3 / PT_PER_MM;
        }
    }

    private final PDFont regular = new PDType1Font(Standard14Fonts.FontName.HELVETICA);
    private final PDFont bold = new PDType1Font(Standard14Fonts.FontName.HELVETICA_BOLD);
    private final MarkerLibrary library;
    private final Path libraryFile;
    private final Options options;

    public MarkerSheet(MarkerLibrary library, Path libraryFile, Options options) {
        this.library = library;
        this.libraryFile = libraryFile;
        this.options = options;
    }

    /** The quiet zone of a marker: one cell, at least {@link #MIN_QUIET_MM}. */
    public static double quietZoneMm(MarkerEntry m, int cellsPerSide) {
        return Math.max(m.sideMm() / cellsPerSide, MIN_QUIET_MM);
    }

    /** Writes the sheets of {@code markers} to {@code out}, atomically; returns where each marker went. */
    public List<Placed> write(List<MarkerEntry> markers, Path out) throws IOException {
        List<Placed> placed = new ArrayList<>();
        try (PDDocument doc = build(markers, placed)) {
            AtomicFiles.write(out, temp -> doc.save(temp.toFile()));
        }
        return placed;
    }

    /** The lowest and highest resolution of {@link #writePngs}, dots per inch. */
    public static final int MIN_DPI = 72;
    public static final int MAX_DPI = 1200;

    /**
     * Writes one PNG a marker into {@code dir} ({@code marker-ID.png}), its page rendered at {@code dpi}:
     * for printing from an image viewer at that resolution, or for a screen. Each file is written
     * atomically. Returns the files in the order of {@code markers}.
     */
    public List<Path> writePngs(List<MarkerEntry> markers, Path dir, int dpi) throws IOException {
        if (dpi < MIN_DPI || dpi > MAX_DPI) {
            throw new IllegalArgumentException("--dpi " + dpi + " is out of range " + MIN_DPI + " to " + MAX_DPI);
        }
        List<Path> out = new ArrayList<>();
        MarkerSheet single = new MarkerSheet(library, libraryFile, new Options(options.paper(), true));
        try (PDDocument doc = single.build(markers, new ArrayList<>())) {
            PDFRenderer renderer = new PDFRenderer(doc);
            for (int i = 0; i < markers.size(); i++) {
                BufferedImage img = renderer.renderImageWithDPI(i, dpi, ImageType.GRAY);
                Path target = dir.resolve("marker-" + markers.get(i).markerId() + ".png");
                AtomicFiles.write(target, temp -> {
                    if (!ImageIO.write(img, "png", temp.toFile())) {
                        throw new IOException("no PNG writer");
                    }
                });
                out.add(target);
            }
        }
        return out;
    }

    /**
     * The sheets as a document the caller closes.
     *
     * @param placed receives where each marker went
     * @throws SheetDoesNotFit naming every marker too large for the paper, and by how much
     */
    public PDDocument build(List<MarkerEntry> markers, List<Placed> placed) throws IOException {
        Paper paper = options.paper();
        double availW = paper.widthMm() - 2 * MARGIN_MM;
        double availH = paper.heightMm() - 2 * MARGIN_MM - FOOTER_MM;
        List<Block> blocks = new ArrayList<>();
        List<String> tooLarge = new ArrayList<>();
        for (MarkerEntry m : markers) {
            Block b = block(m);
            double overW = b.widthMm() - availW;
            double overH = b.heightMm() - availH;
            if (overW > 0 || overH > 0) {
                tooLarge.add(String.format(Locale.ROOT,
                        "marker %d (%s, %.1f mm) does not fit %s: with its quiet zone, crop marks, arrow and labels it "
                                + "needs %.1f x %.1f mm, the page has %.1f x %.1f mm inside its margins (%s)",
                        m.markerId(), m.linkId(), m.sideMm(), paper.name().toLowerCase(Locale.ROOT), b.widthMm(),
                        b.heightMm(), availW, availH, excess(overW, overH)));
            }
            blocks.add(b);
        }
        if (!tooLarge.isEmpty()) {
            throw new SheetDoesNotFit(libraryFile, String.join("; ", tooLarge)
                    + (paper == Paper.A3 ? "" : "; try --paper a3") + " or a smaller PatternSideDimension");
        }
        PDDocument doc = new PDDocument();
        try {
            layOut(doc, blocks, availW, availH, placed);
            return doc;
        } catch (IOException | RuntimeException e) {
            doc.close();
            throw e;
        }
    }

    private static String excess(double overW, double overH) {
        List<String> parts = new ArrayList<>();
        if (overW > 0) {
            parts.add(String.format(Locale.ROOT, "%.1f mm too wide", overW));
        }
        if (overH > 0) {
            parts.add(String.format(Locale.ROOT, "%.1f mm too tall", overH));
        }
        return String.join(" and ", parts);
    }

    private Block block(MarkerEntry m) throws IOException {
        int n = library.dictionary().markerBits() + 2;
        double quiet = quietZoneMm(m, n);
        double cut = m.sideMm() + 2 * quiet;
        double crop = CROP_GAP_MM + CROP_LENGTH_MM;
        double markerW = cut + 2 * crop;
        double width = Math.max(markerW, MIN_TEXT_WIDTH_MM);
        List<Line> lines = new ArrayList<>();
        lines.add(new Line(safe(String.format(Locale.ROOT, "Marker %d   LinkID %s", m.markerId(), m.linkId()), bold),
                bold, 10));
        if (!m.caption().isBlank()) {
            for (String s : wrap(safe(m.caption(), regular), regular, 9, width)) {
                lines.add(new Line(s, regular, 9));
            }
        }
        lines.add(new Line(String.format(Locale.ROOT, "Black square %.1f mm, %s. Cut on the crop marks.",
                m.sideMm(), library.dictionary()), regular, 7));
        for (String para : PastingNotes.paragraphs(library, m)) {
            for (String s : wrap(safe(para, regular), regular, 7, width)) {
                lines.add(new Line(s, regular, 7));
            }
        }
        double textH = 2 + lines.stream().mapToDouble(Line::heightMm).sum();
        double height = ARROW_BAND_MM + markerW + textH;
        return new Block(m, quiet, width, height, lines);
    }

    private void layOut(PDDocument doc, List<Block> blocks, double availW, double availH, List<Placed> placed)
            throws IOException {
        Paper paper = options.paper();
        int i = 0;
        int pageNo = 0;
        while (i < blocks.size()) {
            PDPage page = new PDPage(new PDRectangle((float) (paper.widthMm() * PT_PER_MM),
                    (float) (paper.heightMm() * PT_PER_MM)));
            doc.addPage(page);
            try (PDPageContentStream cs = new PDPageContentStream(doc, page)) {
                double top = paper.heightMm() - MARGIN_MM; // the top of the current row
                double rowH = 0;
                double x = MARGIN_MM;
                int onPage = 0;
                while (i < blocks.size()) {
                    Block b = blocks.get(i);
                    if (onPage > 0 && options.onePerPage()) {
                        break;
                    }
                    if (onPage > 0 && x + b.widthMm() > MARGIN_MM + availW) {
                        // next row
                        top -= rowH + GAP_MM;
                        x = MARGIN_MM;
                        rowH = 0;
                    }
                    if (onPage > 0 && top - b.heightMm() < MARGIN_MM + FOOTER_MM) {
                        break;
                    }
                    placed.add(draw(cs, b, x, top, pageNo));
                    x += b.widthMm() + GAP_MM;
                    rowH = Math.max(rowH, b.heightMm());
                    onPage++;
                    i++;
                }
                footer(cs, paper, pageNo);
            }
            pageNo++;
        }
    }

    /** Draws one block with its top-left corner at (left, top), mm; returns where its square is. */
    private Placed draw(PDPageContentStream cs, Block b, double left, double top, int page) throws IOException {
        MarkerEntry m = b.marker();
        double crop = CROP_GAP_MM + CROP_LENGTH_MM;
        double cut = b.cutMm();
        double markerW = cut + 2 * crop;
        double cx = left + b.widthMm() / 2;
        double cutTop = top - ARROW_BAND_MM - crop;
        double cutLeft = cx - cut / 2;
        double cutBottom = cutTop - cut;
        double sqLeft = cutLeft + b.quietMm();
        double sqBottom = cutBottom + b.quietMm();

        // the black cells, one path filled at once (no seams between neighbouring cells)
        boolean[][] cells = ArucoCells.cells(library.dictionary(), m.markerId());
        int n = cells.length;
        double cell = m.sideMm() / n;
        cs.setNonStrokingColor(0f);
        for (int r = 0; r < n; r++) {
            int c = 0;
            while (c < n) {
                if (!cells[r][c]) {
                    c++;
                    continue;
                }
                int start = c;
                while (c < n && cells[r][c]) {
                    c++;
                }
                // a run of black cells in row r; row 0 is the top of the square
                rect(cs, sqLeft + start * cell, sqBottom + m.sideMm() - (r + 1) * cell, (c - start) * cell, cell);
            }
        }
        cs.fill();

        // crop marks at the four corners of the cut square, outside it
        cs.setStrokingColor(0f);
        cs.setLineWidth(0.25f);
        double[][] corners = {{cutLeft, cutBottom, -1, -1}, {cutLeft + cut, cutBottom, 1, -1},
            {cutLeft + cut, cutBottom + cut, 1, 1}, {cutLeft, cutBottom + cut, -1, 1}};
        for (double[] k : corners) {
            line(cs, k[0] + k[2] * CROP_GAP_MM, k[1], k[0] + k[2] * crop, k[1]);
            line(cs, k[0], k[1] + k[3] * CROP_GAP_MM, k[0], k[1] + k[3] * crop);
        }
        cs.stroke();

        // the up arrow, above the crop marks (outside the quiet zone)
        double arrowBottom = cutTop + crop + 1;
        double arrowTop = top - 1;
        double shaft = 0.8;
        double head = 3.5;
        double headH = 4;
        rect(cs, cx - shaft / 2, arrowBottom, shaft, arrowTop - headH - arrowBottom);
        moveTo(cs, cx - head, arrowTop - headH);
        lineTo(cs, cx + head, arrowTop - headH);
        lineTo(cs, cx, arrowTop);
        cs.closePath();
        cs.fill();
        text(cs, "UP", bold, 8, cx + head + 1.5, arrowTop - headH - 0.5);

        // the labels under the crop marks
        double y = cutBottom - crop - 1;
        for (Line l : b.lines()) {
            y -= l.heightMm();
            text(cs, l.text(), l.font(), l.sizePt(), left, y + 0.6);
        }
        return new Placed(m.markerId(), page, sqLeft, sqBottom, m.sideMm());
    }

    private void footer(PDPageContentStream cs, Paper paper, int page) throws IOException {
        double x0 = MARGIN_MM;
        double y0 = MARGIN_MM + 9;
        cs.setStrokingColor(0f);
        cs.setNonStrokingColor(0f);
        cs.setLineWidth(0.3f);
        line(cs, x0, y0, x0 + 100, y0);
        for (int t = 0; t <= 100; t += 10) {
            double h = t % 50 == 0 ? 3 : 1.8;
            line(cs, x0 + t, y0, x0 + t, y0 + h);
        }
        cs.stroke();
        text(cs, "0", regular, 6, x0 - 0.8, y0 + 3.6);
        text(cs, "50", regular, 6, x0 + 50 - 1.6, y0 + 3.6);
        text(cs, "100 mm", regular, 6, x0 + 100 - 1.6, y0 + 3.6);
        text(cs, "Check bar: 100 mm", regular, 6, x0 + 104, y0 - 0.6);
        double w = paper.widthMm() - 2 * MARGIN_MM;
        double y = y0 - 4;
        for (String s : wrap(PRINT_NOTE, bold, 7, w)) {
            text(cs, s, bold, 7, x0, y);
            y -= 3.2;
        }
        String src = safe(String.format(Locale.ROOT, "%s, %s, %s, page %d", libraryFile == null ? "library"
                : libraryFile.getFileName(), library.dictionary(), library.crs(), page + 1), regular);
        text(cs, src, regular, 6, x0, y);
    }

    private static void rect(PDPageContentStream cs, double x, double y, double w, double h) throws IOException {
        cs.addRect((float) (x * PT_PER_MM), (float) (y * PT_PER_MM), (float) (w * PT_PER_MM), (float) (h * PT_PER_MM));
    }

    private static void line(PDPageContentStream cs, double x0, double y0, double x1, double y1) throws IOException {
        moveTo(cs, x0, y0);
        lineTo(cs, x1, y1);
    }

    private static void moveTo(PDPageContentStream cs, double x, double y) throws IOException {
        cs.moveTo((float) (x * PT_PER_MM), (float) (y * PT_PER_MM));
    }

    private static void lineTo(PDPageContentStream cs, double x, double y) throws IOException {
        cs.lineTo((float) (x * PT_PER_MM), (float) (y * PT_PER_MM));
    }

    static void text(PDPageContentStream cs, String s, PDFont font, double sizePt, double x, double y)
            throws IOException {
        cs.beginText();
        cs.setFont(font, (float) sizePt);
        cs.newLineAtOffset((float) (x * PT_PER_MM), (float) (y * PT_PER_MM));
        cs.showText(s);
        cs.endText();
    }

    /** The text with every character the standard font cannot show replaced by '?' (the map sheet's too). */
    public static String safe(String s, PDFont font) {
        StringBuilder b = new StringBuilder(s.length());
        s.codePoints().forEach(cp -> {
            String ch = new String(Character.toChars(cp));
            try {
                font.encode(ch);
                b.append(ch);
            } catch (IOException | IllegalArgumentException e) {
                b.append('?');
            }
        });
        return b.toString();
    }

    /** The text wrapped into lines no wider than {@code widthMm} at {@code sizePt}. */
    static List<String> wrap(String s, PDFont font, double sizePt, double widthMm) throws IOException {
        List<String> out = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        for (String word : s.split(" +")) {
            String trial = cur.isEmpty() ? word : cur + " " + word;
            if (!cur.isEmpty() && width(trial, font, sizePt) > widthMm) {
                out.add(cur.toString());
                cur = new StringBuilder(word);
            } else {
                cur = new StringBuilder(trial);
            }
        }
        if (!cur.isEmpty()) {
            out.add(cur.toString());
        }
        return out;
    }

    static double width(String s, PDFont font, double sizePt) throws IOException {
        return font.getStringWidth(s) / 1000.0 * sizePt / PT_PER_MM;
    }
}
