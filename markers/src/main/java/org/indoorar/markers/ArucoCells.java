package org.indoorar.markers;

import java.util.List;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

/**
 * The cells of ArUco markers as the tracker's dictionary (OpenCV's) defines them, and the Hamming
 * distances between the codes in use.
 *
 * <p>A pattern is an {@code n x n} grid, {@code n} = the dictionary's bits + 2 (the black border
 * included), row 0 at the top of the printed marker, {@code true} for a black cell.
 */
public final class ArucoCells {

    private ArucoCells() {
    }

    /** The printed cells of marker {@code id} of the dictionary, border included; row 0 is the top. */
    public static boolean[][] cells(ArucoDictionary dictionary, int id) {
        if (!dictionary.isValidId(id)) {
            throw new IllegalArgumentException("marker id " + id + " is not in " + dictionary + " (ids 0 to "
                    + (dictionary.size() - 1) + ")");
        }
        OpenCvNatives.load();
        Dictionary dict = Objdetect.getPredefinedDictionary(dictionary.opencvId());
        int n = dictionary.markerBits() + 2;
        Mat img = new Mat(n, n, CvType.CV_8UC1);
        try {
            // one pixel a cell: the image is the grid itself
            Objdetect.generateImageMarker(dict, id, n, img, 1);
            byte[] px = new byte[n * n];
            img.get(0, 0, px);
            boolean[][] out = new boolean[n][n];
            for (int r = 0; r < n; r++) {
                for (int c = 0; c < n; c++) {
                    out[r][c] = (px[r * n + c] & 0xff) < 128;
                }
            }
            return out;
        } finally {
            img.release();
        }
    }

    /** The inner bits (border left out), row-major, 1 for white, as the detector reads them. */
    public static int[] innerBits(boolean[][] cells) {
        int n = cells.length;
        int nb = n - 2;
        int[] bits = new int[nb * nb];
        for (int r = 0; r < nb; r++) {
            for (int c = 0; c < nb; c++) {
                bits[r * nb + c] = cells[r + 1][c + 1] ? 0 : 1;
            }
        }
        return bits;
    }

    /** The bits turned a quarter turn clockwise, {@code k} times. */
    public static int[] rotated(int[] bits, int k) {
        int nb = (int) Math.round(Math.sqrt(bits.length));
        int[] cur = bits.clone();
        for (int t = 0; t < ((k % 4) + 4) % 4; t++) {
            int[] next = new int[cur.length];
            for (int r = 0; r < nb; r++) {
                for (int c = 0; c < nb; c++) {
                    // clockwise: new (r, c) takes old (nb - 1 - c, r)
                    next[r * nb + c] = cur[(nb - 1 - c) * nb + r];
                }
            }
            cur = next;
        }
        return cur;
    }

    static int hamming(int[] a, int[] b) {
        int d = 0;
        for (int i = 0; i < a.length; i++) {
            d += a[i] != b[i] ? 1 : 0;
        }
        return d;
    }

    /**
     * The smallest Hamming distance between a code and its own quarter, half and three-quarter
     * turns: 0 for a rotationally symmetric pattern, whose orientation the tracker cannot tell.
     */
    public static int selfDistance(int[] bits) {
        int m = Integer.MAX_VALUE;
        for (int k = 1; k < 4; k++) {
            m = Math.min(m, hamming(bits, rotated(bits, k)));
        }
        return m;
    }

    /**
     * The smallest Hamming distance between any two codes of the list, each in any of its four
     * rotations (what the detector must tell apart), and within each code between its rotations.
     * {@link Integer#MAX_VALUE} for an empty list.
     */
    public static int minDistance(List<int[]> codes) {
        int m = Integer.MAX_VALUE;
        for (int i = 0; i < codes.size(); i++) {
            m = Math.min(m, selfDistance(codes.get(i)));
            for (int j = i + 1; j < codes.size(); j++) {
                for (int k = 0; k < 4; k++) {
                    m = Math.min(m, hamming(codes.get(i), rotated(codes.get(j), k)));
                }
            }
        }
        return m;
    }

    /** The inner bits of every id in the list, from the dictionary. */
    public static List<int[]> codes(ArucoDictionary dictionary, List<Integer> ids) {
        return ids.stream().map(id -> innerBits(cells(dictionary, id))).toList();
    }
}
