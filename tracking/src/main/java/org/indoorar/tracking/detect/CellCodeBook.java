package org.indoorar.tracking.detect;

import java.util.Arrays;

/**
 * The code book of a dictionary as the cell model sees it: for every code in each of its four
 * rotations, the albedo of every cell (the black border and the inner bits, 1 white, 0 black), the
 * inner bits that are white, and the map from the extended grid (the cells and a white margin of
 * {@link CellRenderer#MARGIN_CELLS} around them) to the decoder's planes.
 *
 * <p>A code's rotation r means that candidate corner (i + r) mod 4 is the printed corner i. Immutable.
 */
final class CellCodeBook {

    /** Cells per side, border included. */
    final int n;
    /** Inner bits per side. */
    final int nb;
    /** Cells per side of the extended grid: the cells and the margin on both sides. */
    final int ne;
    /** Inner bits in all. */
    final int nBits;
    /** albedo[id][rotation][cell row * n + cell col]: 1 white, 0 black, border included. */
    private final byte[][][] albedo;
    /** on[id][rotation]: the inner-bit indices (row-major over the inner nb x nb grid) that are white. */
    private final int[][][] on;
    /** Extended-grid cell (margin included) to decode plane: bit index, nBits (margin), -1 (border). */
    final int[] plane;

    /**
     * @param printedBits for every id of the dictionary, its inner bits as printed (row-major, 1 white)
     * @param markerBits  inner bits per side (4 for a 4x4 dictionary)
     */
    CellCodeBook(int[][] printedBits, int markerBits) {
        nb = markerBits;
        n = markerBits + 2;
        ne = n + 2 * CellRenderer.MARGIN_CELLS;
        nBits = nb * nb;
        albedo = new byte[printedBits.length][4][];
        on = new int[printedBits.length][4][];
        for (int id = 0; id < printedBits.length; id++) {
            if (printedBits[id].length != nBits) {
                throw new IllegalArgumentException("code " + id + " has " + printedBits[id].length + " bits, expected "
                        + nBits);
            }
            for (int r = 0; r < 4; r++) {
                byte[] a = rotated(printedBits[id], r);
                albedo[id][r] = a;
                int count = 0;
                int[] idx = new int[nBits];
                for (int row = 1; row < n - 1; row++) {
                    for (int col = 1; col < n - 1; col++) {
                        if (a[row * n + col] != 0) {
                            idx[count++] = (row - 1) * nb + (col - 1);
                        }
                    }
                }
                on[id][r] = Arrays.copyOf(idx, count);
            }
        }
        plane = new int[ne * ne];
        for (int ev = 0; ev < ne; ev++) {
            for (int eu = 0; eu < ne; eu++) {
                int cu = eu - CellRenderer.MARGIN_CELLS;
                int cv = ev - CellRenderer.MARGIN_CELLS;
                int p;
                if (cu < 0 || cv < 0 || cu >= n || cv >= n) {
                    p = nBits;
                } else if (cu == 0 || cv == 0 || cu == n - 1 || cv == n - 1) {
                    p = -1;
                } else {
                    p = (cv - 1) * nb + (cu - 1);
                }
                plane[ev * ne + eu] = p;
            }
        }
    }

    /** Codes in the dictionary. */
    int codes() {
        return on.length;
    }

    /** The inner-bit indices that are white for a code in a rotation (do not modify). */
    int[] whiteBits(int id, int rotation) {
        return on[id][rotation];
    }

    /** The cells' albedo in the frame of a candidate whose corner (i + r) mod 4 is the printed corner i. */
    private byte[] rotated(int[] printed, int r) {
        byte[] out = new byte[n * n];
        double[][] p = {{0, 0}, {n, 0}, {n, n}, {0, n}};
        double[] a = p[r % 4];
        double[] b = p[(r + 1) % 4];
        double[] d = p[(r + 3) % 4];
        for (int row = 0; row < nb; row++) {
            for (int col = 0; col < nb; col++) {
                double u = col + 1.5;
                double v = row + 1.5;
                double cu = a[0] + u / n * (b[0] - a[0]) + v / n * (d[0] - a[0]);
                double cv = a[1] + u / n * (b[1] - a[1]) + v / n * (d[1] - a[1]);
                out[(int) Math.floor(cv) * n + (int) Math.floor(cu)] = (byte) printed[row * nb + col];
            }
        }
        return out;
    }

    /**
     * The kind of every cell of the extended grid with one more ring around it, for a code in a
     * rotation: index (ev + 1) * (ne + 2) + (eu + 1) for extended cell (eu, ev); 0 black, 1 white (bits
     * and the margin), 2 beyond the margin. What {@link CellRenderer#render} draws.
     */
    byte[] kinds(int id, int rotation) {
        byte[] code = albedo[id][rotation];
        int w = ne + 2;
        byte[] k = new byte[w * w];
        Arrays.fill(k, (byte) 2);
        for (int ev = 0; ev < ne; ev++) {
            for (int eu = 0; eu < ne; eu++) {
                int cu = eu - CellRenderer.MARGIN_CELLS;
                int cv = ev - CellRenderer.MARGIN_CELLS;
                k[(ev + 1) * w + eu + 1] = cu < 0 || cv < 0 || cu >= n || cv >= n ? 1 : code[cv * n + cu];
            }
        }
        return k;
    }
}
