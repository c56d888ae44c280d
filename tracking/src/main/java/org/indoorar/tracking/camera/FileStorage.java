package org.indoorar.tracking.camera;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;
import org.indoorar.common.error.InputException;
import org.indoorar.common.io.BoundedInput;

/**
 * What the FileStorage readers ({@link FileStorageYamlReader}, {@link FileStorageXmlReader}) share:
 * the parsed values (a scalar or an opencv-matrix, with where each starts), the numbers as
 * FileStorage writes them, the keys the intrinsics need, and the reading of a file's text within
 * {@link #MAX_BYTES}.
 */
final class FileStorage {

    /**
     * The most bytes a camera intrinsics file may have: 1 MB. OpenCV's calibration writes a few KB
     * (its largest output, with every view's reprojection errors and board points, stays far below
     * this); anything larger is not an intrinsics file, and an endless input (a device, a pipe) ends
     * here instead of in an OutOfMemoryError.
     */
    static final int MAX_BYTES = 1 << 20;

    /** The keys the intrinsics are read from; any other key may hold anything. */
    static final Set<String> NEEDED = Set.of("image_width", "image_height", "camera_matrix",
            "distortion_coefficients");

    /** How much of a bad value an error message quotes. */
    private static final int EXCERPT_CHARS = 40;

    private FileStorage() {
    }

    /** A parsed value: a scalar (raw text) or an opencv-matrix; line/column where it starts (1-based). */
    sealed interface Node permits Scalar, Matrix {
        int line();

        int column();
    }

    record Scalar(String text, int line, int column) implements Node {
    }

    /**
     * An opencv-matrix.
     *
     * @param data    the values, row-major
     * @param lines   where each value starts: its line ...
     * @param columns ... and column
     */
    record Matrix(int rows, int cols, double[] data, int[] lines, int[] columns, int line, int column)
            implements Node {
    }

    /**
     * The file's bytes, at most {@link #MAX_BYTES} + 1 of them, read through a bounded stream (never
     * trusting the file's size: a FIFO or a device has none).
     *
     * @throws InputException when the file is missing or unreadable
     */
    static byte[] readBytes(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            return in.readNBytes(MAX_BYTES + 1);
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot be read: " + e.getMessage(), e);
        }
    }

    /**
     * A file's bytes as text.
     *
     * @throws InputException when there are more than {@link #MAX_BYTES} or they are not UTF-8 text
     */
    static String text(Path file, byte[] bytes) {
        if (bytes.length > MAX_BYTES) {
            throw new InputException(file, 0, 0, "more than 1 MB (" + MAX_BYTES + " bytes): camera intrinsics"
                    + " files are a few KB, so this is not one");
        }
        try {
            return BoundedInput.decode(file, bytes, 0, StandardCharsets.UTF_8);
        } catch (InputException e) {
            throw new InputException(file, e.line(), e.column(), "not UTF-8 text (camera intrinsics files are)", e);
        }
    }

    /**
     * Numbers as FileStorage writes them: "0.", "1e-3", ".nan", ".Inf" (not-finite ones are refused
     * where the intrinsics are taken). Checked by hand, in one pass: a regular expression with nested
     * optional digits backtracks quadratically over a long run of digits.
     *
     * @throws NumberFormatException when it is not one
     */
    static double parseNumber(String s) {
        String t = s.strip();
        switch (t.toLowerCase(Locale.ROOT)) {
            case ".nan" -> {
                return Double.NaN;
            }
            case ".inf", "+.inf" -> {
                return Double.POSITIVE_INFINITY;
            }
            case "-.inf" -> {
                return Double.NEGATIVE_INFINITY;
            }
            default -> {
                if (!isDecimal(t)) {
                    throw new NumberFormatException(t);
                }
                return Double.parseDouble(t);
            }
        }
    }

    /** Whether t is [-+]?(digits[.digits?] | .digits)([eE][-+]?digits)?. */
    private static boolean isDecimal(String t) {
        int n = t.length();
        int k = 0;
        if (k < n && (t.charAt(k) == '-' || t.charAt(k) == '+')) {
            k++;
        }
        int whole = 0;
        while (k < n && isDigit(t.charAt(k))) {
            k++;
            whole++;
        }
        int fraction = 0;
        if (k < n && t.charAt(k) == '.') {
            k++;
            while (k < n && isDigit(t.charAt(k))) {
                k++;
                fraction++;
            }
        }
        if (whole == 0 && fraction == 0) {
            return false;
        }
        if (k < n && (t.charAt(k) == 'e' || t.charAt(k) == 'E')) {
            k++;
            if (k < n && (t.charAt(k) == '-' || t.charAt(k) == '+')) {
                k++;
            }
            int exponent = 0;
            while (k < n && isDigit(t.charAt(k))) {
                k++;
                exponent++;
            }
            if (exponent == 0) {
                return false;
            }
        }
        return k == n;
    }

    private static boolean isDigit(char c) {
        return c >= '0' && c <= '9';
    }

    /** A matrix's rows and cols, read as a whole number of at least 0. */
    static int count(Path file, String v, int line, int col, String what) {
        try {
            int n = Integer.parseInt(v.strip());
            if (n < 0) {
                throw new NumberFormatException();
            }
            return n;
        } catch (NumberFormatException e) {
            throw new InputException(file, line, col, what + " must be a whole number, got \"" + excerpt(v) + "\"");
        }
    }

    /** Throws unless there are rows x cols values (the product taken without overflow). */
    static void requireSize(Path file, String key, int rows, int cols, int values, int line, int col) {
        if ((long) rows * cols != values) {
            throw new InputException(file, line, col, key + " is " + rows + "x" + cols + " but has " + values
                    + " values");
        }
    }

    /** The start of a long value, for an error message. */
    static String excerpt(String s) {
        return s.length() <= EXCERPT_CHARS ? s : s.substring(0, EXCERPT_CHARS) + "... (" + s.length() + " characters)";
    }
}
