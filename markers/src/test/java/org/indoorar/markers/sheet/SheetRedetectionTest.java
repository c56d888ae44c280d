package org.indoorar.markers.sheet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.apache.pdfbox.Loader;
import org.apache.pdfbox.pdmodel.PDDocument;
import org.apache.pdfbox.pdmodel.PDPage;
import org.apache.pdfbox.rendering.ImageType;
import org.apache.pdfbox.rendering.PDFRenderer;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.markers.Paper;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * The printed size, verified by re-detection: each page of the written PDF is rendered by PDFBox at
 * 300 dpi, the tracker's detector finds the markers, and their refined corners give the side, which
 * must be within 0.3 mm (3.5 px) of PatternSideDimension, with the right id, the right way up.
 */
class SheetRedetectionTest {

    static final double DPI = 300;
    static final double PX_PER_MM = DPI / 25.4;
    static final double TOLERANCE_MM = 0.3;

    @TempDir
    Path dir;

    static MarkerEntry marker(int id, double sideMm, String caption) {
        return new MarkerEntry(id, "LINK-" + id, caption, sideMm, new Vec3(298700 + id, 5039500, 71.5),
                new Vec3(1, 0, 0), new Vec3(0, 0, 1), new Vec3(0, 0, 1), null, null, null, null);
    }

    /** Renders every page and detects its markers: id to its detections (page-wise). */
    static Map<Integer, List<MarkerDetection>> detectAll(Path pdf, ArucoDictionary dict) throws Exception {
        Map<Integer, List<MarkerDetection>> found = new HashMap<>();
        try (PDDocument doc = Loader.loadPDF(pdf.toFile()); MarkerDetector det = new MarkerDetector(dict)) {
            PDFRenderer r = new PDFRenderer(doc);
            for (int p = 0; p < doc.getNumberOfPages(); p++) {
                PDPage page = doc.getPage(p);
                assertTrue(page.getResources().getXObjectNames().iterator().hasNext() == false,
                        "page " + p + " holds an image: the marker must be vector graphics");
                BufferedImage img = r.renderImageWithDPI(p, (float) DPI, ImageType.GRAY);
                Mat grey = toMat(img);
                try {
                    for (MarkerDetection d : det.detectAll(grey, null, null, null).markers()) {
                        found.computeIfAbsent(d.markerId(), k -> new ArrayList<>()).add(d);
                    }
                } finally {
                    grey.release();
                }
            }
        }
        return found;
    }

    static Mat toMat(BufferedImage img) {
        byte[] px = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        Mat m = new Mat(img.getHeight(), img.getWidth(), CvType.CV_8UC1);
        m.put(0, 0, px);
        return m;
    }

    static double sideMm(MarkerDetection d) {
        return d.meanSidePx() / PX_PER_MM;
    }

    static void assertPrintedRight(MarkerLibrary lib, Path pdf) throws Exception {
        Map<Integer, List<MarkerDetection>> found = detectAll(pdf, lib.dictionary());
        assertEquals(lib.markers().stream().map(MarkerEntry::markerId).sorted().toList(),
                found.keySet().stream().sorted().toList(), "the ids found on the sheets");
        double worst = 0;
        for (MarkerEntry m : lib.markers()) {
            List<MarkerDetection> ds = found.get(m.markerId());
            assertEquals(1, ds.size(), "marker " + m.markerId() + " printed once");
            MarkerDetection d = ds.get(0);
            for (int i = 0; i < 4; i++) {
                int j = (i + 1) % 4;
                double side = Math.hypot(d.x(j) - d.x(i), d.y(j) - d.y(i)) / PX_PER_MM;
                assertEquals(m.sideMm(), side, TOLERANCE_MM, "marker " + m.markerId() + " side " + i);
                worst = Math.max(worst, Math.abs(side - m.sideMm()));
            }
            // up on the page: the printed top edge (corners 0 and 1) is the top of the image
            assertTrue(d.y(0) < d.y(3) && d.y(1) < d.y(2), "marker " + m.markerId() + " is upright");
            assertTrue(d.x(0) < d.x(1), "marker " + m.markerId() + " is not mirrored");
        }
        System.out.printf(java.util.Locale.ROOT, "%s: %d markers, worst side error %.3f mm%n", pdf.getFileName(),
                lib.size(), worst);
    }

    @ParameterizedTest
    @EnumSource(Paper.class)
    void everySizeReadsBackAtItsSideOnEveryPaper(Paper paper) throws Exception {
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(marker(3, 25, "Small one"),
                marker(5, 42.5, "Door 5"), marker(7, 80, "Room 7 \u00e9t\u00e9 \u4e2d"), marker(9, 120, "Corridor 9")));
        Path pdf = dir.resolve("sheets-" + paper + ".pdf");
        List<MarkerSheet.Placed> placed = new MarkerSheet(lib, dir.resolve("lib.xml"),
                new MarkerSheet.Options(paper, false)).write(lib.markers(), pdf);
        assertEquals(4, placed.size());
        assertTrue(placed.stream().mapToInt(MarkerSheet.Placed::page).max().getAsInt() < 4,
                "small markers share pages");
        assertPrintedRight(lib, pdf);
    }

    @Test
    void anotherDictionaryAndOnePerPage() throws Exception {
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_6X6_250, List.of(marker(17, 100, ""),
                marker(249, 60, "last id")));
        Path pdf = dir.resolve("six.pdf");
        List<MarkerSheet.Placed> placed = new MarkerSheet(lib, null, new MarkerSheet.Options(Paper.LETTER, true))
                .write(lib.markers(), pdf);
        assertEquals(List.of(0, 1), placed.stream().map(MarkerSheet.Placed::page).toList());
        assertPrintedRight(lib, pdf);
    }

    @Test
    void theSampleLibraryPrintsOnA3() throws Exception {
        Path sample = Path.of("..", "data", "sample", "markers.xml");
        MarkerLibrary lib = MarkerLibraryXml.load(sample);
        Path pdf = dir.resolve("sample.pdf");
        new MarkerSheet(lib, sample, new MarkerSheet.Options(Paper.A3, false)).write(lib.markers(), pdf);
        assertPrintedRight(lib, pdf);
    }

    @Test
    void aMarkerTooLargeForThePaperIsNamedWithTheExcess() throws Exception {
        MarkerLibrary lib = MarkerLibraryXml.load(Path.of("..", "data", "sample", "markers.xml"));
        Path pdf = dir.resolve("a4.pdf");
        SheetDoesNotFit e = assertThrows(SheetDoesNotFit.class, () -> new MarkerSheet(lib, Path.of("markers.xml"),
                new MarkerSheet.Options(Paper.A4, false)).write(lib.markers(), pdf));
        // 200 mm + two cells of 33.3 mm + crop marks = 280.7 mm wide; A4 has 194 mm inside its margins
        assertTrue(e.getMessage().contains("marker 0 (CORR-7-EAST, 200.0 mm) does not fit a4"), e.getMessage());
        assertTrue(e.getMessage().contains("86.7 mm too wide"), e.getMessage());
        assertTrue(e.getMessage().contains("marker 2"), e.getMessage());
        assertFalse(Files.exists(pdf), "nothing written");
    }
}
