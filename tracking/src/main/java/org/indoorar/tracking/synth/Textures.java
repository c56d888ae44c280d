package org.indoorar.tracking.synth;

import java.util.Random;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Point;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgproc.Imgproc;

/**
 * The procedural textures of the synthetic scene, in one atlas of three square tiles side by side
 * (wall, floor, ceiling: the order of {@link Surface.Kind}), each tile seamless enough to repeat:
 * a painted wall with low-frequency stains and grain and, optionally, clutter (posters, notes, a door
 * frame, cables, signs, printed text); floor tiles; ceiling panels. 8-bit BGR.
 */
final class Textures {

    private Textures() {
    }

    static Mat atlas(int tile, boolean clutter, long seed) {
        Random r = new Random(seed);
        Mat atlas = new Mat(tile, 3 * tile, CvType.CV_8UC3);
        Mat wall = atlas.submat(new Rect(0, 0, tile, tile));
        Mat floor = atlas.submat(new Rect(tile, 0, tile, tile));
        Mat ceiling = atlas.submat(new Rect(2 * tile, 0, tile, tile));
        paint(wall, new Scalar(188, 196, 204), 14, r);
        if (clutter) {
            clutter(wall, r);
        }
        paint(floor, new Scalar(112, 118, 122), 18, r);
        grid(floor, tile / 8, new Scalar(70, 72, 74), 2);
        paint(ceiling, new Scalar(222, 224, 226), 6, r);
        grid(ceiling, tile / 7, new Scalar(160, 160, 165), 3);
        wall.release();
        floor.release();
        ceiling.release();
        return atlas;
    }

    /** A base colour with smooth stains (a few octaves of value noise) and fine grain. */
    private static void paint(Mat dst, Scalar base, double amplitude, Random r) {
        int size = dst.rows();
        Mat acc = new Mat(size, size, CvType.CV_32FC1, new Scalar(0));
        double amp = amplitude;
        for (int cells = 4; cells <= size / 2; cells *= 4) {
            Mat small = new Mat(cells, cells, CvType.CV_32FC1);
            float[] v = new float[cells * cells];
            for (int i = 0; i < v.length; i++) {
                v[i] = (float) ((r.nextDouble() * 2 - 1) * amp);
            }
            small.put(0, 0, v);
            // wrap: pad the grid with its own opposite edges, enlarge, keep the middle: seamless tiles
            int step = size / cells;
            Mat padded = new Mat();
            Core.copyMakeBorder(small, padded, 2, 2, 2, 2, Core.BORDER_WRAP);
            Mat up = new Mat();
            Imgproc.resize(padded, up, new Size((cells + 4.0) * step, (cells + 4.0) * step), 0, 0, Imgproc.INTER_CUBIC);
            Core.add(acc, up.submat(new Rect(2 * step, 2 * step, size, size)), acc);
            small.release();
            padded.release();
            up.release();
            amp *= 0.5;
        }
        Mat base3 = new Mat(size, size, CvType.CV_32FC3, base);
        Mat acc3 = new Mat();
        Imgproc.cvtColor(acc, acc3, Imgproc.COLOR_GRAY2BGR);
        Core.add(base3, acc3, base3);
        base3.convertTo(dst, CvType.CV_8UC3);
        acc.release();
        acc3.release();
        base3.release();
    }

    private static void grid(Mat dst, int step, Scalar colour, int thickness) {
        int size = dst.rows();
        for (int p = 0; p < size; p += step) {
            Imgproc.line(dst, new Point(p, 0), new Point(p, size - 1), colour, thickness);
            Imgproc.line(dst, new Point(0, p), new Point(size - 1, p), colour, thickness);
        }
    }

    private static Scalar randomColour(Random r, int lo, int hi) {
        return new Scalar(lo + r.nextInt(hi - lo), lo + r.nextInt(hi - lo), lo + r.nextInt(hi - lo));
    }

    private static final String[] WORDS = {"EXIT", "Room 2.104", "HVAC", "Fire door keep closed", "Inspection",
        "Level 2", "Mechanical", "NO ENTRY", "Notice", "Elevator", "Stairs", "Lab"};

    private static void clutter(Mat wall, Random r) {
        int size = wall.rows();
        // a door frame: a dark vertical band with a lighter door leaf
        int doorX = r.nextInt(size - 260);
        Imgproc.rectangle(wall, new Point(doorX, size * 0.15), new Point(doorX + 250, size), new Scalar(55, 70, 95), -1);
        Imgproc.rectangle(wall, new Point(doorX + 14, size * 0.15 + 14), new Point(doorX + 236, size),
                new Scalar(95, 125, 160), -1);
        Imgproc.circle(wall, new Point(doorX + 205, size * 0.62), 7, new Scalar(180, 180, 185), -1);
        // posters with inner blocks and a title
        for (int i = 0; i < 6; i++) {
            int w = 80 + r.nextInt(140);
            int h = 100 + r.nextInt(140);
            int x = r.nextInt(size - w);
            int y = r.nextInt(size - h);
            Imgproc.rectangle(wall, new Point(x, y), new Point(x + w, y + h), randomColour(r, 60, 240), -1);
            for (int j = 0; j < 4; j++) {
                int bx = x + 6 + r.nextInt(Math.max(1, w - 40));
                int by = y + 6 + r.nextInt(Math.max(1, h - 40));
                Imgproc.rectangle(wall, new Point(bx, by), new Point(bx + 10 + r.nextInt(30), by + 8 + r.nextInt(30)),
                        randomColour(r, 20, 250), -1);
            }
            Imgproc.putText(wall, WORDS[r.nextInt(WORDS.length)], new Point(x + 4, y + h - 8),
                    Imgproc.FONT_HERSHEY_SIMPLEX, 0.5, new Scalar(20, 20, 20), 1, Imgproc.LINE_AA);
        }
        // sticky notes
        for (int i = 0; i < 10; i++) {
            int x = r.nextInt(size - 30);
            int y = r.nextInt(size - 30);
            Imgproc.rectangle(wall, new Point(x, y), new Point(x + 22, y + 22), new Scalar(90, 230, 240), -1);
        }
        // cables and a skirting board
        for (int i = 0; i < 3; i++) {
            int y = r.nextInt(size);
            Imgproc.line(wall, new Point(0, y), new Point(size - 1, y + r.nextInt(9) - 4), new Scalar(40, 40, 40), 2,
                    Imgproc.LINE_AA);
        }
        Imgproc.rectangle(wall, new Point(0, size - 30), new Point(size - 1, size - 1), new Scalar(70, 70, 75), -1);
        // signs and text
        for (int i = 0; i < 8; i++) {
            Imgproc.putText(wall, WORDS[r.nextInt(WORDS.length)], new Point(r.nextInt(size - 200), 20 + r.nextInt(size - 40)),
                    Imgproc.FONT_HERSHEY_SIMPLEX, 0.6 + r.nextDouble(), randomColour(r, 10, 120), 2, Imgproc.LINE_AA);
        }
        Imgproc.rectangle(wall, new Point(size * 0.7, size * 0.1), new Point(size * 0.7 + 90, size * 0.1 + 40),
                new Scalar(40, 40, 200), -1);
        Imgproc.putText(wall, "EXIT", new Point(size * 0.7 + 12, size * 0.1 + 30), Imgproc.FONT_HERSHEY_SIMPLEX, 1,
                new Scalar(250, 250, 250), 2, Imgproc.LINE_AA);
    }
}
