package org.indoorar.common.pose;

import org.indoorar.common.error.InputException;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CodingErrorAction;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.BoundedInput;

/**
 * The pose CSV of DESIGN.md, one row per frame under the header {@value #HEADER}.
 *
 * <p>Columns: {@code frame} (0-based index of the frame in its source), {@code time_ms} (the
 * frame's timestamp, ms), {@code tracked} (1 or 0), the camera centre {@code x,y,z} in world
 * coordinates (E, N, H, metres; written with 6 decimals, i.e. to the micrometre, and read into doubles,
 * never floats), the quaternion {@code qw,qx,qy,qz} rotating camera-frame vectors (OpenCV axes) into
 * world (9 decimals), and {@code markers}, the ids used, separated by {@code ;}. Untracked rows have
 * {@code tracked=0} and empty pose and marker fields.
 *
 * <p>The tracker appends a twelfth column, {@code err_mm} ({@link #ERROR_COLUMN}): its predicted 1-sigma
 * position error, mm (2 decimals; empty when not tracked), written under the header
 * {@value #HEADER_WITH_ERROR}. Ground truths and older files have no such column.
 *
 * <p>Reading checks every row and fails with {@link InputException} at the file, line and column
 * of the first bad field. Frame indices must increase and timestamps must not decrease. When the
 * header's twelfth column is {@code err_mm} it is read into {@link TrackedPose#errMm()} (empty: NaN);
 * other columns after {@code markers} are ignored, as the contract says.
 *
 * <p>This is the one codec of the pose CSV: tracking writes it, gis reads it as a track layer,
 * the application replays it.
 */
public final class PoseCsv {

    /** The header line, exactly. */
    public static final String HEADER = "frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers";

    /** The name of the tracker's trailing column. */
    public static final String ERROR_COLUMN = "err_mm";

    /** The header of a file with the tracker's predicted error, exactly. */
    public static final String HEADER_WITH_ERROR = HEADER + "," + ERROR_COLUMN;

    /** How far from 1 a quaternion's norm may be on reading (the CSV rounds to 9 decimals). */
    public static final double QUATERNION_NORM_TOLERANCE = 1e-6;

    private static final int COLUMNS = 11;

    private PoseCsv() {
    }

    /**
     * One row as written with the {@code err_mm} column (without the line end): the row of
     * {@link #formatRow(TrackedPose)}, a comma, the error with 2 decimals (empty when NaN).
     */
    public static String formatRowWithError(TrackedPose p) {
        String row = formatRow(p);
        return Double.isNaN(p.errMm()) ? row + "," : row + String.format(Locale.ROOT, ",%.2f", p.errMm());
    }

    /** One row as written (without the line end). */
    public static String formatRow(TrackedPose p) {
        StringBuilder sb = new StringBuilder();
        sb.append(p.frame()).append(',').append(p.timeMs()).append(',');
        if (!p.tracked()) {
            return sb.append("0,,,,,,,,").toString();
        }
        Vec3 c = p.pose().position();
        Quat q = p.pose().rotation();
        double n = Math.sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
        sb.append("1,").append(String.format(Locale.ROOT, "%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f,",
                c.x(), c.y(), c.z(), q.w() / n, q.x() / n, q.y() / n, q.z() / n));
        for (int i = 0; i < p.markers().size(); i++) {
            if (i > 0) {
                sb.append(';');
            }
            sb.append(p.markers().get(i));
        }
        return sb.toString();
    }

    /** Writes a whole track atomically (temporary file, then move). */
    public static void write(Path file, List<TrackedPose> poses) throws IOException {
        try (PoseCsvWriter w = new PoseCsvWriter(file)) {
            for (TrackedPose p : poses) {
                w.write(p);
            }
        }
    }

    /**
     * The most a pose CSV may hold, bytes: 256 MiB (an hour at 30 frames a second is about 10 MB).
     * Reading stops there, so an endless input (a pipe, /dev/zero) is an error, not a full memory.
     */
    public static final long MAX_BYTES = 256L << 20;

    /** Reads a whole pose CSV (at most {@link #MAX_BYTES}). */
    public static List<TrackedPose> read(Path file) {
        return read(file, MAX_BYTES);
    }

    /** Reads a whole pose CSV of at most {@code limit} bytes. */
    static List<TrackedPose> read(Path file, long limit) {
        List<TrackedPose> out = new ArrayList<>();
        int lineNo = 0;
        CharsetDecoder utf8 = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
        try (BufferedReader r = new BufferedReader(new InputStreamReader(
                BoundedInput.open(file, limit, "a pose CSV"), utf8))) {
            String header = r.readLine();
            lineNo = 1;
            if (header == null) {
                throw new InputException(file, 0, 0, "empty file: a pose CSV starts with the header " + HEADER);
            }
            if (header.startsWith("\uFEFF")) {
                header = header.substring(1);
            }
            if (!header.strip().equals(HEADER) && !header.startsWith(HEADER + ",")) {
                throw new InputException(file, 1, 1, "the header must be \"" + HEADER + "\", it is \"" + header + "\"");
            }
            boolean withError = header.strip().startsWith(HEADER_WITH_ERROR)
                    && (header.strip().length() == HEADER_WITH_ERROR.length()
                    || header.strip().charAt(HEADER_WITH_ERROR.length()) == ',');
            String line;
            TrackedPose previous = null;
            while ((line = r.readLine()) != null) {
                lineNo++;
                if (line.isBlank()) {
                    continue;
                }
                TrackedPose p = parseRow(file, lineNo, line, withError);
                if (previous != null && p.frame() <= previous.frame()) {
                    throw new InputException(file, lineNo, 1, "frame " + p.frame() + " does not come after frame "
                            + previous.frame());
                }
                if (previous != null && p.timeMs() < previous.timeMs()) {
                    throw new InputException(file, lineNo, line.indexOf(',') + 2, "time_ms " + p.timeMs()
                            + " is before the previous row's " + previous.timeMs());
                }
                out.add(p);
                previous = p;
            }
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (CharacterCodingException e) {
            throw new InputException(file, lineNo + 1, 0, "not UTF-8 text", e);
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot be read: " + e.getMessage(), e);
        }
        return out;
    }

    /** Parses one data row; {@code lineNo} is 1-based, for messages. */
    static TrackedPose parseRow(Path file, int lineNo, String line) {
        return parseRow(file, lineNo, line, false);
    }

    /** Parses one data row, with the {@code err_mm} column when {@code withError}. */
    static TrackedPose parseRow(Path file, int lineNo, String line, boolean withError) {
        String[] f = line.split(",", -1);
        int[] col = new int[f.length];
        for (int i = 1; i < f.length; i++) {
            col[i] = col[i - 1] + f[i - 1].length() + 1;
        }
        if (f.length < COLUMNS) {
            throw new InputException(file, lineNo, 1, "expected " + COLUMNS + " fields (" + HEADER + "), found "
                    + f.length);
        }
        int frame = (int) parseLong(file, lineNo, col[0] + 1, "frame", f[0], 0, Integer.MAX_VALUE);
        long time = parseLong(file, lineNo, col[1] + 1, "time_ms", f[1], 0, Long.MAX_VALUE);
        String tracked = f[2].strip();
        if (tracked.equals("0")) {
            for (int i = 3; i < COLUMNS; i++) {
                if (!f[i].isBlank()) {
                    throw new InputException(file, lineNo, col[i] + 1, "an untracked row (tracked=0) must leave "
                            + name(i) + " empty, it has \"" + f[i] + "\"");
                }
            }
            return TrackedPose.untracked(frame, time);
        }
        if (!tracked.equals("1")) {
            throw new InputException(file, lineNo, col[2] + 1, "tracked must be 0 or 1, got \"" + f[2] + "\"");
        }
        double[] v = new double[7];
        for (int i = 0; i < 7; i++) {
            String s = f[3 + i].strip();
            try {
                if (s.isEmpty()) {
                    throw new NumberFormatException();
                }
                v[i] = Double.parseDouble(s);
            } catch (NumberFormatException e) {
                throw new InputException(file, lineNo, col[3 + i] + 1, name(3 + i) + " is not a number: \"" + f[3 + i]
                        + "\"");
            }
            if (!Double.isFinite(v[i])) {
                throw new InputException(file, lineNo, col[3 + i] + 1, name(3 + i) + " is not finite: \"" + f[3 + i]
                        + "\"");
            }
        }
        double norm = Math.sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
        if (Math.abs(norm - 1) > QUATERNION_NORM_TOLERANCE) {
            throw new InputException(file, lineNo, col[6] + 1, String.format(Locale.ROOT,
                    "the quaternion (qw,qx,qy,qz) must have norm 1, it has %.9f", norm));
        }
        List<Integer> ids = new ArrayList<>();
        String m = f[10].strip();
        if (!m.isEmpty()) {
            for (String id : m.split(";", -1)) {
                ids.add((int) parseLong(file, lineNo, col[10] + 1, "marker id", id, 0, Integer.MAX_VALUE));
            }
        }
        double err = Double.NaN;
        if (withError && f.length > COLUMNS && !f[COLUMNS].isBlank()) {
            String s = f[COLUMNS].strip();
            try {
                err = Double.parseDouble(s);
            } catch (NumberFormatException e) {
                err = -1;
            }
            if (!(err >= 0) || Double.isInfinite(err)) {
                throw new InputException(file, lineNo, col[COLUMNS] + 1, ERROR_COLUMN
                        + " must be empty or a number of 0 or more (mm), got \"" + f[COLUMNS] + "\"");
            }
        }
        Quat q = new Quat(v[3] / norm, v[4] / norm, v[5] / norm, v[6] / norm);
        return new TrackedPose(frame, time, true, new Pose(new Vec3(v[0], v[1], v[2]), q), ids, err);
    }

    private static String name(int column) {
        return HEADER.split(",")[column];
    }

    private static long parseLong(Path file, int line, int col, String what, String s, long min, long max) {
        try {
            long v = Long.parseLong(s.strip());
            if (v < min || v > max) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new InputException(file, line, col, what + " must be a whole number from " + min
                    + (max == Long.MAX_VALUE || max == Integer.MAX_VALUE ? " up" : " to " + max) + ", got \"" + s + "\"");
        }
    }
}
