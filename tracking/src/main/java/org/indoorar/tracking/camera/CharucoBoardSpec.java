package org.indoorar.tracking.camera;

import java.util.Locale;
import org.indoorar.config.library.ArucoDictionary;

/**
 * A ChArUco calibration board as OpenCV defines it: a chessboard of {@code cols} x {@code rows}
 * squares with an ArUco marker in each white square.
 *
 * @param cols        squares along x (OpenCV's {@code squaresX}, the board's width)
 * @param rows        squares along y ({@code squaresY})
 * @param squareM     side of a chessboard square, metres
 * @param markerM     side of a marker's black square, metres (less than {@code squareM})
 * @param dictionary  the markers' dictionary
 * @param legacy      OpenCV's pre-4.6 layout (differs only for an even number of rows)
 */
public record CharucoBoardSpec(int cols, int rows, double squareM, double markerM, ArucoDictionary dictionary,
                               boolean legacy) {

    public CharucoBoardSpec {
        if (cols < 2 || rows < 2) {
            throw new IllegalArgumentException("a ChArUco board has at least 2x2 squares, got " + cols + "x" + rows);
        }
        if (!(squareM > 0) || !(markerM > 0) || markerM >= squareM) {
            throw new IllegalArgumentException("need 0 < marker side < square side, got square " + squareM
                    + " m and marker " + markerM + " m");
        }
        if (dictionary == null) {
            throw new IllegalArgumentException("dictionary is missing");
        }
    }

    /** The board's inner chessboard corners (the calibration points): (cols-1) x (rows-1). */
    public int cornerCount() {
        return (cols - 1) * (rows - 1);
    }

    /**
     * Parses {@code COLSxROWS:SQUARE_M:MARKER_M:DICTIONARY[:legacy]}, e.g. {@code 5x7:0.04:0.02:DICT_6X6_250}.
     *
     * @throws IllegalArgumentException saying which part is wrong and what is expected
     */
    public static CharucoBoardSpec parse(String spec) {
        String usage = " (expected COLSxROWS:SQUARE_M:MARKER_M:DICTIONARY, e.g. 5x7:0.04:0.02:DICT_6X6_250)";
        String[] p = spec.trim().split(":");
        if (p.length != 4 && p.length != 5) {
            throw new IllegalArgumentException("\"" + spec + "\" has " + p.length + " parts" + usage);
        }
        String[] size = p[0].toLowerCase(Locale.ROOT).split("x");
        int cols;
        int rows;
        try {
            if (size.length != 2) {
                throw new NumberFormatException();
            }
            cols = Integer.parseInt(size[0].trim());
            rows = Integer.parseInt(size[1].trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("board size \"" + p[0] + "\" is not COLSxROWS" + usage);
        }
        double square = metres(p[1], "square side", usage);
        double marker = metres(p[2], "marker side", usage);
        ArucoDictionary dict = ArucoDictionary.byName(p[3]).orElseThrow(() -> new IllegalArgumentException(
                "unknown dictionary \"" + p[3] + "\": use an OpenCV name such as DICT_4X4_50 or DICT_6X6_250"));
        boolean legacy = false;
        if (p.length == 5) {
            if (!p[4].equalsIgnoreCase("legacy")) {
                throw new IllegalArgumentException("the fifth part may only be \"legacy\", got \"" + p[4] + "\"");
            }
            legacy = true;
        }
        return new CharucoBoardSpec(cols, rows, square, marker, dict, legacy);
    }

    private static double metres(String s, String what, String usage) {
        try {
            double v = Double.parseDouble(s.trim());
            if (!(v > 0) || !Double.isFinite(v)) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(what + " \"" + s + "\" is not a positive number of metres" + usage);
        }
    }

    @Override
    public String toString() {
        return cols + "x" + rows + ":" + squareM + ":" + markerM + ":" + dictionary + (legacy ? ":legacy" : "");
    }
}
