package org.indoorar.markers.map;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.apache.pdfbox.pdmodel.PDDocument;
import org.apache.pdfbox.pdmodel.PDPage;
import org.apache.pdfbox.pdmodel.PDPageContentStream;
import org.apache.pdfbox.pdmodel.common.PDRectangle;
import org.apache.pdfbox.pdmodel.font.PDFont;
import org.apache.pdfbox.pdmodel.font.PDType1Font;
import org.apache.pdfbox.pdmodel.font.Standard14Fonts;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.markers.ArucoCells;
import org.indoorar.markers.Paper;
import org.indoorar.markers.sheet.MarkerSheet;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;

/**
 * The paper map of Case Study 3: the campus footprints drawn north up at 1:s on one page, with a
 * marker printed on the map, and the library entry that puts the campus where the paper map lies.
 *
 * <p>Frames: a paper point (x, y) millimetres from the page's lower-left corner is the world point
 * {@code E = e0 + (x - x0) s / 1000}, {@code N = n0 + (y - y0) s / 1000} ({@link Layout}). The marker
 * lies face up on the table (normal +H, up = map north, so its x axis is east); its entry's location is
 * the world point under its centre, at the ground height given. Tracked with tracking scale s, a camera
 * d metres above the paper is s d metres above the campus (docs/architecture.md, "the tracking scale").
 *
 * <p>The footprints are filled (mid grey, no outline), the labels black; the scale bar, the north
 * arrow, the 100 mm check bar and the printing note are in the footer, outside the map's frame.
 */
public final class MapSheet {

    /** The scales tried, in order, when the map does not fit the paper at the one asked for. */
    public static final int[] NICE_SCALES = {500, 750, 1000, 1250, 1500, 2000, 2500, 3000, 4000, 5000, 7500, 10000,
        15000, 20000, 25000, 50000, 100000};
    /** The grey of the footprints (0 black, 1 white). */
    public static final float FOOTPRINT_GREY = 0.6f;
    /** The band above the map for the title, millimetres. */
    public static final double TITLE_MM = 10;
    /** The band below the map for the scale bar, north arrow, check bar and note, millimetres. */
    public static final double FOOTER_MM = 30;

    static final double PT_PER_MM = 72.0 / 25.4;

    /**
     * What to draw.
     *
     * @param title       the map's title (the campus name)
     * @param scale       the scale asked for (1:scale)
     * @param paper       the paper; drawn in portrait or landscape, whichever fits better
     * @param centre      the world point at the map's centre, or null for the layer's centre
     * @param markerId    the marker's id (DICT_4X4_50)
     * @param markerMm    the black square's side, millimetres
     * @param groundH     the height of the campus ground, metres (the marker entry's H)
     * @param labelAttr   the attribute that labels a footprint (null: none)
     */
    public record Options(String title, int scale, Paper paper, Vec3 centre, int markerId, double markerMm,
                          double groundH, String labelAttr) {
    }

    /**
     * Where the map went on its page.
     *
     * @param scale      the scale drawn (1:scale): the one asked for, or the first of {@link #NICE_SCALES} that fits
     * @param landscape  whether the page is turned
     * @param pageWmm    the page's width, millimetres
     * @param pageHmm    the page's height, millimetres
     * @param mapLeft    the map frame's lower-left corner and size, millimetres
     * @param centre     the world point at the frame's centre
     * @param markerX    the marker's centre on the page, millimetres
     * @param marker     the library entry of the marker
     */
    public record Layout(int scale, boolean landscape, double pageWmm, double pageHmm, double mapLeft, double mapBottom,
                         double mapW, double mapH, Vec3 centre, double markerX, double markerY, MarkerEntry marker,
                         boolean whole) {

        /** The paper point (mm) of a world point. */
        public double[] paperOf(double e, double n) {
            return new double[] {mapLeft + mapW / 2 + (e - centre.x()) * 1000 / scale,
                mapBottom + mapH / 2 + (n - centre.y()) * 1000 / scale};
        }

        /** The world point (E, N) of a paper point (mm). */
        public double[] worldOf(double xMm, double yMm) {
            return new double[] {centre.x() + (xMm - mapLeft - mapW / 2) * scale / 1000.0,
                centre.y() + (yMm - mapBottom - mapH / 2) * scale / 1000.0};
        }
    }

    private final PDFont regular = new PDType1Font(Standard14Fonts.FontName.HELVETICA);
    private final PDFont bold = new PDType1Font(Standard14Fonts.FontName.HELVETICA_BOLD);

    /** Lays out the map of {@code layer} (in the campus CRS, metres); see {@link Layout}. */
    public static Layout layOut(FeatureLayer layer, Options o) {
        Envelope b = layer.bounds();
        if (b.isNull()) {
            throw new IllegalArgumentException("the layer has no geometry to draw");
        }
        Vec3 centre = o.centre() != null ? o.centre() : new Vec3(b.centre().x, b.centre().y, o.groundH());
        Layout best = null;
        for (boolean landscape : new boolean[] {false, true}) {
            double pw = landscape ? o.paper().heightMm() : o.paper().widthMm();
            double ph = landscape ? o.paper().widthMm() : o.paper().heightMm();
            double mw = pw - 2 * MarkerSheet.MARGIN_MM;
            double mh = ph - 2 * MarkerSheet.MARGIN_MM - TITLE_MM - FOOTER_MM;
            // the extent from the centre to the farthest side, doubled, must fit
            double needW = 2 * Math.max(centre.x() - b.getMinX(), b.getMaxX() - centre.x());
            double needH = 2 * Math.max(centre.y() - b.getMinY(), b.getMaxY() - centre.y());
            int scale = o.scale();
            boolean whole = needW * 1000 / scale <= mw && needH * 1000 / scale <= mh;
            if (!whole && o.centre() == null) {
                for (int s : NICE_SCALES) {
                    if (s >= o.scale() && needW * 1000 / s <= mw && needH * 1000 / s <= mh) {
                        scale = s;
                        whole = true;
                        break;
                    }
                }
            }
            Layout l = new Layout(scale, landscape, pw, ph, MarkerSheet.MARGIN_MM, MarkerSheet.MARGIN_MM + FOOTER_MM,
                    mw, mh, centre, 0, 0, null, whole);
            if (best == null || (l.whole() && !best.whole()) || (l.whole() == best.whole() && l.scale() < best.scale())) {
                best = l;
            }
        }
        // the marker in the map's lower-right corner, inside the frame, on its white quiet zone
        int cells = ArucoDictionary.DICT_4X4_50.markerBits() + 2;
        double quiet = MarkerSheet.quietZoneMm(marker(o, Vec3.ZERO, best.scale()), cells);
        double inset = 4 + quiet + o.markerMm() / 2;
        double mx = best.mapLeft() + best.mapW() - inset;
        double my = best.mapBottom() + inset;
        if (o.markerMm() + 2 * quiet + 8 > Math.min(best.mapW(), best.mapH()) / 2) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "a %.0f mm marker takes more than half the map's %.0f x %.0f mm frame", o.markerMm(), best.mapW(),
                    best.mapH()));
        }
        double[] w = best.worldOf(mx, my);
        MarkerEntry m = marker(o, new Vec3(w[0], w[1], o.groundH()), best.scale());
        return new Layout(best.scale(), best.landscape(), best.pageWmm(), best.pageHmm(), best.mapLeft(),
                best.mapBottom(), best.mapW(), best.mapH(), best.centre(), mx, my, m, best.whole());
    }

    private static MarkerEntry marker(Options o, Vec3 at, int scale) {
        // face up on the table, its up arrow to the map's north: its x axis is east
        return new MarkerEntry(o.markerId(), "MAP", "Paper map 1:" + scale, o.markerMm(), at, new Vec3(0, 0, 1),
                new Vec3(0, 1, 0), new Vec3(0, 1, 0), null, null, null,
                "Paper map sheet: lay the map flat, north up; track with tracking scale " + scale);
    }

    /**
     * The library that holds the map's marker, in the campus CRS, with the map's tracking scale (a session
     * setting: the file does not keep it; run the tracker with the same scale).
     */
    public static MarkerLibrary library(Layout l, String crs) {
        return new MarkerLibrary(crs, ArucoDictionary.DICT_4X4_50, List.of(l.marker()), l.scale());
    }

    /** Writes the map sheet of {@code layer} laid out as {@code l}, atomically. */
    public void write(FeatureLayer layer, Layout l, Options o, Path out) throws IOException {
        try (PDDocument doc = new PDDocument()) {
            PDPage page = new PDPage(new PDRectangle((float) (l.pageWmm() * PT_PER_MM), (float) (l.pageHmm() * PT_PER_MM)));
            doc.addPage(page);
            try (PDPageContentStream cs = new PDPageContentStream(doc, page)) {
                draw(cs, layer, l, o);
            }
            AtomicFiles.write(out, t -> doc.save(t.toFile()));
        }
    }

    private void draw(PDPageContentStream cs, FeatureLayer layer, Layout l, Options o) throws IOException {
        // clip to the frame: a map larger than the paper (a --centre window) is cut at it
        cs.saveGraphicsState();
        rect(cs, l.mapLeft(), l.mapBottom(), l.mapW(), l.mapH());
        cs.clip();
        cs.setNonStrokingColor(FOOTPRINT_GREY);
        for (Feature f : layer.features()) {
            if (f.geometry() != null) {
                addGeometry(cs, f.geometry(), l);
            }
        }
        cs.fillEvenOdd();
        cs.setNonStrokingColor(0f);
        if (o.labelAttr() != null) {
            for (Feature f : layer.features()) {
                String label = label(f, o.labelAttr());
                if (f.geometry() == null || label == null) {
                    continue;
                }
                Point c = f.geometry().getInteriorPoint();
                double[] p = l.paperOf(c.getX(), c.getY());
                String s = safe(label);
                double w = regular.getStringWidth(s) / 1000 * 6 / PT_PER_MM;
                text(cs, s, regular, 6, p[0] - w / 2, p[1] - 1);
            }
        }
        cs.restoreGraphicsState();

        // the marker on its white quiet zone
        MarkerEntry m = l.marker();
        boolean[][] cells = ArucoCells.cells(ArucoDictionary.DICT_4X4_50, m.markerId());
        int n = cells.length;
        double side = m.sideMm();
        double quiet = MarkerSheet.quietZoneMm(m, n);
        double x0 = l.markerX() - side / 2;
        double y0 = l.markerY() - side / 2;
        cs.setNonStrokingColor(1f);
        rect(cs, x0 - quiet, y0 - quiet, side + 2 * quiet, side + 2 * quiet);
        cs.fill();
        cs.setNonStrokingColor(0f);
        double cell = side / n;
        for (int r = 0; r < n; r++) {
            for (int c = 0; c < n; c++) {
                if (cells[r][c]) {
                    int start = c;
                    while (c + 1 < n && cells[r][c + 1]) {
                        c++;
                    }
                    rect(cs, x0 + start * cell, y0 + side - (r + 1) * cell, (c - start + 1) * cell, cell);
                }
            }
        }
        cs.fill();

        // frame
        cs.setStrokingColor(0f);
        cs.setLineWidth(0.4f);
        rect(cs, l.mapLeft(), l.mapBottom(), l.mapW(), l.mapH());
        cs.stroke();

        // title
        double top = l.pageHmm() - MarkerSheet.MARGIN_MM;
        text(cs, safe(o.title() + String.format(Locale.ROOT, "   1:%d", l.scale())), bold, 12, l.mapLeft(), top - 6);
        // footer: scale bar, north arrow, check bar, note
        double fy = MarkerSheet.MARGIN_MM;
        double barM = niceBar(l.scale(), Math.min(80, l.mapW() / 3));
        double barMm = barM * 1000 / l.scale();
        double by = fy + FOOTER_MM - 8;
        cs.setNonStrokingColor(0f);
        rect(cs, l.mapLeft(), by, barMm, 1.2);
        cs.fill();
        text(cs, "0", regular, 6, l.mapLeft() - 0.8, by + 2);
        text(cs, String.format(Locale.ROOT, "%.0f m (1:%d at 100 %%)", barM, l.scale()), regular, 6,
                l.mapLeft() + barMm - 1, by + 2);
        // north arrow
        double nx = l.mapLeft() + l.mapW() - 6;
        moveTo(cs, nx - 2.5, by - 3);
        lineTo(cs, nx + 2.5, by - 3);
        lineTo(cs, nx, by + 4);
        cs.closePath();
        cs.fill();
        text(cs, "N", bold, 8, nx - 1.3, by + 5);
        // check bar
        double cy = fy + 9;
        cs.setLineWidth(0.3f);
        moveTo(cs, l.mapLeft(), cy);
        lineTo(cs, l.mapLeft() + 100, cy);
        for (int t = 0; t <= 100; t += 10) {
            moveTo(cs, l.mapLeft() + t, cy);
            lineTo(cs, l.mapLeft() + t, cy + (t % 50 == 0 ? 3 : 1.8));
        }
        cs.stroke();
        text(cs, "Check bar: 100 mm", regular, 6, l.mapLeft() + 104, cy - 0.6);
        text(cs, safe(String.format(Locale.ROOT, "Print at 100 %% (\"actual size\"). Marker %d, %.0f mm: lay the map "
                + "flat, north up, and track with tracking scale %d.", m.markerId(), m.sideMm(), l.scale())), bold, 7,
                l.mapLeft(), cy - 4.5);
        text(cs, safe("Footprints: " + layer.source() + " (" + layer.crs() + ")"), regular, 6, l.mapLeft(), cy - 7.5);
    }

    static String label(Feature f, String attr) {
        String s = f.text(attr);
        if (s == null || s.isBlank()) {
            return null;
        }
        int dash = s.indexOf(" - ");
        if (dash > 0) {
            s = s.substring(0, dash);
        }
        return s.length() > 24 ? s.substring(0, 23) + "." : s;
    }

    /** A round length for the scale bar (1, 2 or 5 times a power of ten metres) no longer than maxMm on paper. */
    static double niceBar(int scale, double maxMm) {
        double maxM = maxMm * scale / 1000;
        double p = Math.pow(10, Math.floor(Math.log10(maxM)));
        for (double k : new double[] {5, 2, 1}) {
            if (k * p <= maxM) {
                return k * p;
            }
        }
        return p;
    }

    private static void addGeometry(PDPageContentStream cs, Geometry g, Layout l) throws IOException {
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Geometry part = g.getGeometryN(i);
            if (part instanceof Polygon p) {
                ring(cs, p.getExteriorRing(), l);
                for (int h = 0; h < p.getNumInteriorRing(); h++) {
                    ring(cs, p.getInteriorRingN(h), l);
                }
            } else if (part != g && part.getNumGeometries() > 0) {
                addGeometry(cs, part, l);
            }
        }
    }

    private static void ring(PDPageContentStream cs, LineString ring, Layout l) throws IOException {
        Coordinate[] cs2 = ring.getCoordinates();
        for (int i = 0; i < cs2.length; i++) {
            double[] p = l.paperOf(cs2[i].x, cs2[i].y);
            if (i == 0) {
                moveTo(cs, p[0], p[1]);
            } else {
                lineTo(cs, p[0], p[1]);
            }
        }
        cs.closePath();
    }

    private String safe(String s) {
        return MarkerSheet.safe(s, regular);
    }

    private static void rect(PDPageContentStream cs, double x, double y, double w, double h) throws IOException {
        cs.addRect((float) (x * PT_PER_MM), (float) (y * PT_PER_MM), (float) (w * PT_PER_MM), (float) (h * PT_PER_MM));
    }

    private static void moveTo(PDPageContentStream cs, double x, double y) throws IOException {
        cs.moveTo((float) (x * PT_PER_MM), (float) (y * PT_PER_MM));
    }

    private static void lineTo(PDPageContentStream cs, double x, double y) throws IOException {
        cs.lineTo((float) (x * PT_PER_MM), (float) (y * PT_PER_MM));
    }

    private static void text(PDPageContentStream cs, String s, PDFont font, double sizePt, double x, double y)
            throws IOException {
        cs.beginText();
        cs.setFont(font, (float) sizePt);
        cs.newLineAtOffset((float) (x * PT_PER_MM), (float) (y * PT_PER_MM));
        cs.showText(s);
        cs.endText();
    }

    /** Renders the first page of a written sheet to a PNG, atomically. */
    public static void renderPng(Path pdf, Path png, int dpi) throws IOException {
        try (PDDocument doc = org.apache.pdfbox.Loader.loadPDF(pdf.toFile())) {
            java.awt.image.BufferedImage img = new org.apache.pdfbox.rendering.PDFRenderer(doc)
                    .renderImageWithDPI(0, dpi, org.apache.pdfbox.rendering.ImageType.RGB);
            AtomicFiles.write(png, t -> {
                if (!javax.imageio.ImageIO.write(img, "png", t.toFile())) {
                    throw new IOException("no PNG writer");
                }
            });
        }
    }

    /** The layers' features together (for a campus of several layers). */
    public static List<Feature> features(List<FeatureLayer> layers) {
        List<Feature> all = new ArrayList<>();
        layers.forEach(x -> all.addAll(x.features()));
        return all;
    }
}
