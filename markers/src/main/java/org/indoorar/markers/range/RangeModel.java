package org.indoorar.markers.range;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.Reader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.error.InputException;

/**
 * The detection-range model: from how large a marker looks and how obliquely it is seen, whether
 * the tracker finds it and how well it then places the camera.
 *
 * <p>A marker of side s (metres) at distance d (metres) seen by a camera of focal length f (pixels)
 * spans {@code p = f s / d} pixels. It is detected when {@code p >= minSidePx(a)} at the view angle
 * a off its normal (interpolated between the table's rows; beyond the last row it is not detected),
 * and the camera position from it alone is then off by about {@code errorK(a) * d / p} metres. The
 * resolution enters through f, the size and distance through p.
 *
 * <p>The table is measured ({@link RangeMeasurement}) and kept as a small CSV in the project
 * ({@link #DEFAULT_RESOURCE}); its comment lines say what it was measured on.
 *
 * @param source what the table was measured on (the comment lines of its file)
 */
public record RangeModel(String source, List<Row> rows) {

    /** The project's measured table. */
    public static final String DEFAULT_RESOURCE = "/org/indoorar/markers/range/range-model.csv";
    /** The CSV header of the table. */
    public static final String HEADER = "angle_deg,min_side_px,error_k,samples";

    /**
     * One angle of the table.
     *
     * @param angleDeg  view angle off the marker's normal, degrees
     * @param minSidePx the smallest apparent side (f s / d, pixels) at which the marker is found in at
     *                  least nine frames of ten
     * @param errorK    the position error, metres, times the apparent side over the distance (median)
     * @param samples   how many marker views the row was measured from
     */
    public record Row(double angleDeg, double minSidePx, double errorK, int samples) {
    }

    public RangeModel {
        rows = List.copyOf(rows);
        if (rows.isEmpty()) {
            throw new IllegalArgumentException("a range model needs at least one row");
        }
        for (int i = 1; i < rows.size(); i++) {
            if (!(rows.get(i).angleDeg() > rows.get(i - 1).angleDeg())) {
                throw new IllegalArgumentException("the rows' angles must increase");
            }
        }
    }

    /** The project's table. */
    public static RangeModel standard() {
        try (InputStream in = RangeModel.class.getResourceAsStream(DEFAULT_RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException("missing resource " + DEFAULT_RESOURCE);
            }
            return parse(null, new InputStreamReader(in, StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Reads a table file (the format {@link #toCsv()} writes). */
    public static RangeModel read(Path file) {
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            if (Files.size(file) > 1 << 20) {
                throw new InputException(file, "a range table is a few lines; this file is over 1 MiB");
            }
            return parse(file, r);
        } catch (IOException e) {
            throw new InputException(file, "cannot read the range table: " + e.getMessage(), e);
        }
    }

    static RangeModel parse(Path file, Reader reader) throws IOException {
        BufferedReader in = new BufferedReader(reader);
        StringBuilder source = new StringBuilder();
        List<Row> rows = new ArrayList<>();
        String line;
        int no = 0;
        boolean header = false;
        while ((line = in.readLine()) != null) {
            no++;
            String t = line.strip();
            if (t.isEmpty()) {
                continue;
            }
            if (t.startsWith("#")) {
                source.append(source.isEmpty() ? "" : " ").append(t.substring(1).strip());
                continue;
            }
            if (!header) {
                if (!t.equals(HEADER)) {
                    throw new InputException(file, no, 1, "expected the header '" + HEADER + "'");
                }
                header = true;
                continue;
            }
            String[] f = t.split(",", -1);
            if (f.length != 4) {
                throw new InputException(file, no, 1, "expected 4 fields, got " + f.length);
            }
            try {
                Row r = new Row(Double.parseDouble(f[0]), Double.parseDouble(f[1]), Double.parseDouble(f[2]),
                        Integer.parseInt(f[3].strip()));
                if (!(r.minSidePx() > 0) || !(r.errorK() >= 0) || !Double.isFinite(r.minSidePx())
                        || !Double.isFinite(r.errorK()) || !(r.angleDeg() >= 0 && r.angleDeg() < 90)) {
                    throw new InputException(file, no, 1, "angle must be 0 to 90, min_side_px positive, error_k >= 0");
                }
                if (!rows.isEmpty() && !(r.angleDeg() > rows.get(rows.size() - 1).angleDeg())) {
                    throw new InputException(file, no, 1, "the angles must increase from row to row");
                }
                rows.add(r);
            } catch (NumberFormatException e) {
                throw new InputException(file, no, 1, "not a number: " + e.getMessage());
            }
        }
        if (rows.isEmpty()) {
            throw new InputException(file, no, 0, "the range table has no rows");
        }
        return new RangeModel(source.toString(), rows);
    }

    /** The table as CSV, the source as comment lines. */
    public String toCsv() {
        StringBuilder b = new StringBuilder();
        for (String s : source.split("(?<=\\.) ")) {
            if (!s.isBlank()) {
                b.append("# ").append(s.strip()).append('\n');
            }
        }
        b.append(HEADER).append('\n');
        for (Row r : rows) {
            b.append(String.format(Locale.ROOT, "%.1f,%.2f,%.4f,%d%n", r.angleDeg(), r.minSidePx(), r.errorK(),
                    r.samples()));
        }
        return b.toString();
    }

    /** The largest view angle off the normal at which a marker is found at all, degrees. */
    public double maxAngleDeg() {
        return rows.get(rows.size() - 1).angleDeg();
    }

    /** The smallest apparent side at this view angle, pixels; infinite beyond {@link #maxAngleDeg()}. */
    public double minSidePx(double angleDeg) {
        return interpolate(angleDeg, true);
    }

    /** The error coefficient at this view angle (see the class comment); infinite beyond the last row. */
    public double errorK(double angleDeg) {
        return interpolate(angleDeg, false);
    }

    private double interpolate(double a, boolean side) {
        a = Math.abs(a);
        if (a > maxAngleDeg() + 1e-9) {
            return Double.POSITIVE_INFINITY;
        }
        Row first = rows.get(0);
        if (a <= first.angleDeg()) {
            return side ? first.minSidePx() : first.errorK();
        }
        for (int i = 1; i < rows.size(); i++) {
            Row lo = rows.get(i - 1);
            Row hi = rows.get(i);
            if (a <= hi.angleDeg()) {
                double t = (a - lo.angleDeg()) / (hi.angleDeg() - lo.angleDeg());
                return side ? lo.minSidePx() + t * (hi.minSidePx() - lo.minSidePx())
                        : lo.errorK() + t * (hi.errorK() - lo.errorK());
            }
        }
        Row last = rows.get(rows.size() - 1);
        return side ? last.minSidePx() : last.errorK();
    }

    /** The apparent side f s / d, pixels. */
    public static double sidePx(double sideM, double distanceM, double focalPx) {
        return focalPx * sideM / distanceM;
    }

    /** Whether a marker of side s at distance d and view angle a is found. */
    public boolean detectable(double sideM, double distanceM, double angleDeg, double focalPx) {
        return sidePx(sideM, distanceM, focalPx) >= minSidePx(angleDeg);
    }

    /** The farthest distance at which a marker of side s is found at view angle a, metres (0 beyond the angles). */
    public double rangeM(double sideM, double angleDeg, double focalPx) {
        double m = minSidePx(angleDeg);
        return Double.isInfinite(m) ? 0 : focalPx * sideM / m;
    }

    /** The smallest side that is found at distance d and view angle a, metres (infinite beyond the angles). */
    public double requiredSideM(double distanceM, double angleDeg, double focalPx) {
        return minSidePx(angleDeg) * distanceM / focalPx;
    }

    /** The expected camera position error from this marker alone, metres (infinite when it is not found). */
    public double expectedErrorM(double sideM, double distanceM, double angleDeg, double focalPx) {
        if (!detectable(sideM, distanceM, angleDeg, focalPx)) {
            return Double.POSITIVE_INFINITY;
        }
        return errorK(angleDeg) * distanceM / sidePx(sideM, distanceM, focalPx);
    }
}
