package org.indoorar.markers.map;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.apache.pdfbox.Loader;
import org.apache.pdfbox.pdmodel.PDDocument;
import org.apache.pdfbox.rendering.ImageType;
import org.apache.pdfbox.rendering.PDFRenderer;
import org.indoorar.common.testing.RealData;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.Layers;
import org.indoorar.markers.Paper;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.joml.Matrix4d;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Envelope;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.Point;
import org.opencv.imgproc.Imgproc;

/**
 * The map sheet, verified through the printed marker: the page is rendered at 300 dpi, the marker
 * is detected, and the footprints' extreme points found in the image (the westmost and northmost
 * grey pixels) are mapped through the detected marker and the written library entry, with the map's
 * tracking scale, to world coordinates, which must be the layer's within 1 mm on paper (0.5 m at 1:500).
 */
class MapSheetTest {

    static final double DPI = 300;
    static final double PX_PER_MM = DPI / 25.4;

    @TempDir
    Path dir;

    /** Three footprints; the first one's north-west corner is the layer's westmost and northmost point. */
    static final String LAYER = """
            {"type": "FeatureCollection",
             "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32188"}},
             "features": [
              {"type": "Feature", "id": "A", "properties": {"name": "A"}, "geometry": {"type": "Polygon",
               "coordinates": [[[298600.25, 5039650.75], [298625.25, 5039650.75], [298625.25, 5039630.75],
                                [298600.25, 5039630.75], [298600.25, 5039650.75]]]}},
              {"type": "Feature", "id": "B", "properties": {"name": "B"}, "geometry": {"type": "Polygon",
               "coordinates": [[[298640, 5039620], [298680, 5039625], [298675, 5039590], [298645, 5039595],
                                [298640, 5039620]]]}},
              {"type": "Feature", "id": "C", "properties": {"name": "Hall"}, "geometry": {"type": "Polygon",
               "coordinates": [[[298605, 5039600], [298630, 5039600], [298630, 5039570], [298605, 5039570],
                                [298605, 5039600]]]}}
             ]}
            """;

    record Measured(double westE, double northN, double scale) {
    }

    /** Draws the sheet, renders it, detects the marker and maps the extreme grey pixels to the world. */
    Measured drawAndMeasure(FeatureLayer layer, MapSheet.Options o, String name) throws Exception {
        MapSheet.Layout l = MapSheet.layOut(layer, o);
        Path pdf = dir.resolve(name + ".pdf");
        new MapSheet().write(layer, l, o, pdf);
        Path libFile = dir.resolve(name + "-markers.xml");
        MarkerLibraryXml.save(MapSheet.library(l, "EPSG:32188"), libFile);
        // the file does not keep the tracking scale: the session sets it
        MarkerLibrary lib = MarkerLibraryXml.load(libFile).withTrackingScale(l.scale());

        BufferedImage img;
        try (PDDocument doc = Loader.loadPDF(pdf.toFile())) {
            img = new PDFRenderer(doc).renderImageWithDPI(0, (float) DPI, ImageType.GRAY);
        }
        int w = img.getWidth();
        int h = img.getHeight();
        byte[] px = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        Mat grey = new Mat(h, w, CvType.CV_8UC1);
        grey.put(0, 0, px);
        MarkerDetection d;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50)) {
            List<MarkerDetection> found = det.detectAll(grey, null, null, null).markers();
            assertEquals(1, found.size(), "one marker on the map");
            d = found.get(0);
        }
        assertEquals(o.markerId(), d.markerId());
        assertEquals(o.markerMm(), d.meanSidePx() / PX_PER_MM, 0.3, "the marker's printed side");

        // the map frame, 2 mm inside, without the marker and its quiet zone
        int fx0 = (int) Math.ceil((l.mapLeft() + 2) * PX_PER_MM);
        int fx1 = (int) Math.floor((l.mapLeft() + l.mapW() - 2) * PX_PER_MM);
        int fy0 = (int) Math.ceil((l.pageHmm() - l.mapBottom() - l.mapH() + 2) * PX_PER_MM);
        int fy1 = (int) Math.floor((l.pageHmm() - l.mapBottom() - 2) * PX_PER_MM);
        double margin = o.markerMm() / 6 * PX_PER_MM + 10;
        double mx0 = Math.min(d.x(0), d.x(3)) - margin;
        double mx1 = Math.max(d.x(1), d.x(2)) + margin;
        double my0 = Math.min(d.y(0), d.y(1)) - margin;
        double my1 = Math.max(d.y(2), d.y(3)) + margin;
        int band = Math.round(255 * MapSheet.FOOTPRINT_GREY);
        int west = Integer.MAX_VALUE;
        int westRow = -1;
        int north = Integer.MAX_VALUE;
        int northCol = -1;
        for (int y = fy0; y <= fy1 - 3; y++) {
            for (int x = fx0; x <= fx1 - 3; x++) {
                if (x >= mx0 && x <= mx1 && y >= my0 && y <= my1) {
                    continue;
                }
                if (solid(px, w, x, y, band)) {
                    if (x < west) {
                        west = x;
                        westRow = y;
                    }
                    if (y < north) {
                        north = y;
                        northCol = x;
                    }
                }
            }
        }
        assertTrue(west < Integer.MAX_VALUE, "footprints drawn");
        // pixel centres: the first fully covered pixel lies within a pixel of the edge
        double[] westWorld = world(lib, d, west - 0.5 + 0.5, westRow);
        double[] northWorld = world(lib, d, northCol, north - 0.5 + 0.5);
        grey.release();
        return new Measured(westWorld[0], northWorld[1], l.scale());
    }

    /** A 3 x 3 patch of footprint grey (text edges and the marker's anti-aliasing are thinner). */
    static boolean solid(byte[] px, int w, int x, int y, int band) {
        for (int dy = 0; dy < 3; dy++) {
            for (int dx = 0; dx < 3; dx++) {
                int v = px[(y + dy) * w + x + dx] & 0xff;
                if (Math.abs(v - band) > 3) {
                    return false;
                }
            }
        }
        return true;
    }

    /** An image point through the detected marker (its homography) and the library entry, to world E, N. */
    static double[] world(MarkerLibrary lib, MarkerDetection d, double x, double y) {
        double half = lib.get(0).sideMetres() / 2;
        MatOfPoint2f img = new MatOfPoint2f(new Point(d.x(0), d.y(0)), new Point(d.x(1), d.y(1)),
                new Point(d.x(2), d.y(2)), new Point(d.x(3), d.y(3)));
        MatOfPoint2f marker = new MatOfPoint2f(new Point(-half, half), new Point(half, half), new Point(half, -half),
                new Point(-half, -half));
        Mat hom = Imgproc.getPerspectiveTransform(img, marker);
        MatOfPoint2f in = new MatOfPoint2f(new Point(x, y));
        MatOfPoint2f out = new MatOfPoint2f();
        Core.perspectiveTransform(in, out, hom);
        Point p = out.toArray()[0];
        // a camera at that paper point: T_CM is the inverse of the marker-frame translation to it
        Matrix4d cameraFromMarker = new Matrix4d().translation(p.x, p.y, 0).invert();
        var pose = lib.userInWorld(lib.get(0).markerId(), cameraFromMarker);
        return new double[] {pose.position().x(), pose.position().y()};
    }

    @Test
    void aFootprintCornerOnPaperLandsOnItsWorldCoordinateAt1To500() throws Exception {
        Path f = dir.resolve("campus.geojson");
        Files.writeString(f, LAYER);
        FeatureLayer layer = Layers.read(f).get(0);
        MapSheet.Options o = new MapSheet.Options("Test campus", 500, Paper.A4, null, 7, 40, 30.0, "name");
        Measured m = drawAndMeasure(layer, o, "small");
        assertEquals(500, m.scale(), "it fits at 1:500");
        double tol = 1.0 * m.scale() / 1000; // 1 mm on paper
        System.out.printf(java.util.Locale.ROOT, "map 1:%.0f: west edge off by %.3f m, north edge by %.3f m%n", m.scale(),
                m.westE() - 298600.25, m.northN() - 5039650.75);
        assertEquals(298600.25, m.westE(), tol, "building A's west edge");
        assertEquals(5039650.75, m.northN(), tol, "building A's north edge");
    }

    @Test
    void theConcordiaFootprintsAtTheScaleThatFits() throws Exception {
        Path f = RealData.concordia("concordia_buildings_mtm8.geojson");
        assumeTrue(f != null && Files.exists(f), "real data absent");
        FeatureLayer layer = Layers.read(f).get(0).transformedTo(Crs.MTM8);
        // the downtown campus only: the features of campus SGW
        layer = new FeatureLayer(layer.source(), layer.name(), layer.crs(), layer.attributeNames(),
                layer.features().stream().filter(x -> "SGW".equals(x.text("campus"))).toList(), layer.issues());
        MapSheet.Options o = new MapSheet.Options("Concordia SGW", 500, Paper.A4, null, 3, 30, 30.0, "name");
        Measured m = drawAndMeasure(layer, o, "sgw");
        assertTrue(m.scale() > 500, "the downtown campus does not fit A4 at 1:500");
        Envelope b = layer.bounds();
        double tol = 1.0 * m.scale() / 1000;
        System.out.printf(java.util.Locale.ROOT, "SGW map 1:%.0f: west off by %.3f m, north by %.3f m%n", m.scale(),
                m.westE() - b.getMinX(), m.northN() - b.getMaxY());
        assertEquals(b.getMinX(), m.westE(), tol, "westmost vertex");
        assertEquals(b.getMaxY(), m.northN(), tol, "northmost vertex");
    }
}
