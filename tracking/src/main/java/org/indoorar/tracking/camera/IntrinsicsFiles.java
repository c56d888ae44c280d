package org.indoorar.tracking.camera;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import org.indoorar.common.error.InputException;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.tracking.camera.FileStorage.Matrix;
import org.indoorar.tracking.camera.FileStorage.Node;
import org.indoorar.tracking.camera.FileStorage.Scalar;

/**
 * Camera intrinsics files in OpenCV's FileStorage formats, YAML ({@code .yml}, {@code .yaml}) and XML
 * ({@code .xml}), with the keys OpenCV's calibration samples write: {@code image_width},
 * {@code image_height}, {@code camera_matrix} (3x3 {@code opencv-matrix}) and
 * {@code distortion_coefficients} (1xN or Nx1, N = 0, 4, 5, 8, 12 or 14). Other keys (calibration time,
 * flags, reprojection error) are read past.
 *
 * <p>OpenCV's Java bindings have no FileStorage, so the project reads and writes the subset of the two
 * formats those files use itself: {@link FileStorageYamlReader}, {@link FileStorageXmlReader} (chosen
 * by the content: XML starts with "&lt;") and {@link IntrinsicsWriter}; this class checks what they
 * read and makes it a {@link CameraIntrinsics}. Errors name the file, line and column:
 * {@link InputException}. Writing is atomic (temporary file, then move).
 *
 * <p>Limits: a file of at most {@link #MAX_BYTES} (1 MB; read through a bounded stream, so a device
 * or a pipe ends there too); every number of the camera matrix and the distortion finite, and every
 * distortion coefficient at most {@link #MAX_DISTORTION} in magnitude; XML elements nested at most
 * {@link FileStorageXmlReader#MAX_DEPTH} deep, and no DOCTYPE.
 */
public final class IntrinsicsFiles {

    /** The most bytes an intrinsics file may have (see {@link FileStorage#MAX_BYTES}). */
    public static final int MAX_BYTES = FileStorage.MAX_BYTES;

    /**
     * The largest magnitude of a distortion coefficient: 10,000. Calibrations of real lenses give
     * coefficients of order 0.001 to 10 (OpenCV's rational model, whose numerator and denominator
     * terms cancel, up to a few hundred); a larger one would move points at the image's edge by
     * thousands of image widths, which no lens does: the file is broken, and the tracker's arithmetic
     * on such a model overflows.
     */
    public static final double MAX_DISTORTION = 1e4;

    /** The narrowest field of view read, degrees (a long telephoto lens is about 2 degrees). */
    public static final double MIN_FOV_DEG = 0.1;
    /** The widest field of view a pinhole model can hold, degrees (a fisheye's 180 is past it). */
    public static final double MAX_FOV_DEG = 179;

    private IntrinsicsFiles() {
    }

    /** The file formats. */
    public enum Format {
        YAML, XML;

        /** By file extension: {@code .xml} is XML, anything else YAML. */
        public static Format of(Path file) {
            String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
            return n.endsWith(".xml") ? XML : YAML;
        }
    }

    /**
     * Reads intrinsics; the file must give {@code image_width} and {@code image_height}.
     *
     * @throws InputException when the file is missing, malformed, incomplete or past a limit
     */
    public static CameraIntrinsics read(Path file) {
        return read(file, 0, 0);
    }

    /**
     * Reads intrinsics; when the file gives no image size (older OpenCV samples write only the
     * matrices), the size given here is taken. Pass 0, 0 to require the size in the file.
     *
     * @throws InputException when the file is missing, malformed, incomplete or past a limit
     */
    public static CameraIntrinsics read(Path file, int defaultWidth, int defaultHeight) {
        return parse(file, FileStorage.readBytes(file), null, defaultWidth, defaultHeight);
    }

    /**
     * Intrinsics from a file's bytes (what {@link #read(Path, int, int)} does once it has read them).
     *
     * @param file   the file, for messages
     * @param format how to read them; null: by the content (XML starts with "&lt;", anything else is YAML)
     */
    static CameraIntrinsics parse(Path file, byte[] bytes, Format format, int defaultWidth, int defaultHeight) {
        String text = FileStorage.text(file, bytes);
        boolean xml = format == null ? text.stripLeading().startsWith("<") : format == Format.XML;
        Map<String, Node> nodes = xml ? new FileStorageXmlReader(file).read(text)
                : new FileStorageYamlReader(file).read(text);
        return toIntrinsics(file, nodes, defaultWidth, defaultHeight);
    }

    /** Writes intrinsics in the format of the file's extension. */
    public static void write(Path file, CameraIntrinsics k) throws IOException {
        write(file, k, Map.of());
    }

    /**
     * Writes intrinsics, with extra scalar keys written first (e.g. {@code calibration_time},
     * {@code avg_reprojection_error}); numbers are written as numbers, anything else as a string.
     */
    public static void write(Path file, CameraIntrinsics k, Map<String, ?> extras) throws IOException {
        String content = Format.of(file) == Format.XML ? IntrinsicsWriter.toXml(k, extras)
                : IntrinsicsWriter.toYaml(k, extras);
        AtomicFiles.write(file, temp -> Files.writeString(temp, content, StandardCharsets.UTF_8));
    }

    private static CameraIntrinsics toIntrinsics(Path file, Map<String, Node> nodes, int defW, int defH) {
        Node km = nodes.get("camera_matrix");
        if (km == null) {
            throw new InputException(file, 0, 0, "no camera_matrix (an OpenCV camera intrinsics file has "
                    + "image_width, image_height, camera_matrix and distortion_coefficients)");
        }
        Matrix k = matrix(file, "camera_matrix", km);
        if (k.rows() != 3 || k.cols() != 3) {
            throw new InputException(file, k.line(), k.column(), "camera_matrix must be 3x3, it is "
                    + k.rows() + "x" + k.cols());
        }
        requireFinite(file, "camera_matrix", k);
        double[] d = k.data();
        if (d[3] != 0 || d[6] != 0 || d[7] != 0 || Math.abs(d[8] - 1) > 1e-9) {
            throw new InputException(file, k.line(), k.column(),
                    "camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1], its last rows are not");
        }
        if (Math.abs(d[1]) > 1e-9 * Math.abs(d[0])) {
            throw new InputException(file, k.line(), k.column(), "camera_matrix has a skew of " + d[1]
                    + "; skewed cameras are not supported");
        }
        double[] dist = new double[0];
        Node dn = nodes.get("distortion_coefficients");
        if (dn != null) {
            Matrix dm = matrix(file, "distortion_coefficients", dn);
            if (dm.rows() != 1 && dm.cols() != 1 && dm.data().length > 0) {
                throw new InputException(file, dm.line(), dm.column(), "distortion_coefficients must be 1xN or Nx1, it is "
                        + dm.rows() + "x" + dm.cols());
            }
            int n = dm.data().length;
            if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
                throw new InputException(file, dm.line(), dm.column(), "distortion_coefficients has " + n
                        + " values; OpenCV uses 4, 5, 8, 12 or 14");
            }
            requireFinite(file, "distortion_coefficients", dm);
            for (int i = 0; i < n; i++) {
                if (Math.abs(dm.data()[i]) > MAX_DISTORTION) {
                    throw new InputException(file, dm.lines()[i], dm.columns()[i], "distortion_coefficients value "
                            + (i + 1) + " is " + dm.data()[i] + "; a coefficient must be at most 10000 in magnitude"
                            + " (real lenses calibrate to coefficients of 0.001 to a few hundred; this model would"
                            + " move points at the image's edge by thousands of image widths)");
                }
            }
            dist = dm.data();
        }
        int w = sizeValue(file, nodes, "image_width", defW);
        int h = sizeValue(file, nodes, "image_height", defH);
        requirePlausibleCamera(file, k, w, h);
        try {
            return new CameraIntrinsics(w, h, d[0], d[4], d[2], d[5], dist);
        } catch (IllegalArgumentException e) {
            throw new InputException(file, k.line(), k.column(), e.getMessage(), e);
        }
    }

    /**
     * Throws, naming the value's place, for a camera no lens makes: a field of view outside
     * {@link #MIN_FOV_DEG} to {@link #MAX_FOV_DEG} degrees (fx = 1e300 or 1e-300 tracked nothing,
     * with exit 0), or a principal point more than an image width or height outside the image.
     */
    private static void requirePlausibleCamera(Path file, Matrix k, int w, int h) {
        double[] d = k.data();
        String[] names = {"fx", "fy"};
        int[] at = {0, 4};
        int[] size = {w, h};
        for (int i = 0; i < 2; i++) {
            double f = d[at[i]];
            double fov = f > 0 ? Math.toDegrees(2 * Math.atan(size[i] / (2 * f))) : Double.NaN;
            if (!(fov >= MIN_FOV_DEG && fov <= MAX_FOV_DEG)) {
                throw new InputException(file, k.lines()[at[i]], k.columns()[at[i]], String.format(Locale.ROOT,
                        "camera_matrix %s is %s: with the image %d px %s that is a field of view of %s; a camera's "
                        + "is %.1f to %.0f degrees", names[i], d[at[i]], size[i], i == 0 ? "wide" : "high",
                        Double.isNaN(fov) ? "none" : String.format(Locale.ROOT, "%.4g degrees", fov),
                        MIN_FOV_DEG, MAX_FOV_DEG));
            }
        }
        int[] c = {2, 5};
        for (int i = 0; i < 2; i++) {
            double v = d[c[i]];
            if (v < -size[i] || v > 2.0 * size[i]) {
                throw new InputException(file, k.lines()[c[i]], k.columns()[c[i]], String.format(Locale.ROOT,
                        "camera_matrix %s is %s: the principal point is more than the image's %s (%d px) outside it",
                        i == 0 ? "cx" : "cy", v, i == 0 ? "width" : "height", size[i]));
            }
        }
    }

    /** Throws, naming the value's place, unless every value of the matrix is a finite number. */
    private static void requireFinite(Path file, String key, Matrix m) {
        for (int i = 0; i < m.data().length; i++) {
            if (!Double.isFinite(m.data()[i])) {
                throw new InputException(file, m.lines()[i], m.columns()[i], key + " value " + (i + 1) + " is "
                        + m.data()[i] + ", not a finite number");
            }
        }
    }

    private static int sizeValue(Path file, Map<String, Node> nodes, String key, int def) {
        Node n = nodes.get(key);
        if (n == null) {
            if (def > 0) {
                return def;
            }
            throw new InputException(file, 0, 0, "no " + key + ": the file does not say which image size it was"
                    + " calibrated for (give the size separately)");
        }
        if (!(n instanceof Scalar s)) {
            throw new InputException(file, n.line(), n.column(), key + " must be a number, it is a matrix");
        }
        try {
            int v = Integer.parseInt(s.text().trim());
            if (v <= 0) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new InputException(file, s.line(), s.column(), key + " must be a positive whole number of pixels,"
                    + " got \"" + FileStorage.excerpt(s.text()) + "\"");
        }
    }

    private static Matrix matrix(Path file, String key, Node n) {
        if (n instanceof Matrix m) {
            return m;
        }
        throw new InputException(file, n.line(), n.column(), key + " must be an opencv-matrix (rows, cols, dt, data)");
    }
}
