package org.indoorar.gis.track;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gis.GisDataException;

/**
 * Reads the pose CSV contract of the design notes (header
 * {@code frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers}; untracked frames have
 * {@code tracked=0} and empty fields; marker ids separated by {@code ;}). A small reader of its
 * own so that gis does not depend on the tracking module.
 */
public final class PoseCsv {

    /** The header line. */
    public static final String HEADER = "frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers";

    private PoseCsv() {
    }

    /** Reads every row; a bad row fails with file, line and column (the 1-based field). */
    public static List<TrackPoint> read(Path file) throws IOException, GisDataException {
        String src = file.getFileName().toString();
        List<TrackPoint> out = new ArrayList<>();
        try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String header = r.readLine();
            if (header == null || !header.strip().replace("\uFEFF", "").equals(HEADER)) {
                throw new GisDataException(src + ":1:1: expected the header '" + HEADER + "', found '"
                        + (header == null ? "" : header) + "'");
            }
            String line;
            int n = 1;
            while ((line = r.readLine()) != null) {
                n++;
                if (line.isBlank()) {
                    continue;
                }
                out.add(row(src, n, line));
            }
        }
        return out;
    }

    private static TrackPoint row(String src, int line, String text) throws GisDataException {
        String[] f = text.split(",", -1);
        if (f.length != 11) {
            throw new GisDataException(src + ":" + line + ":1: expected 11 fields, found " + f.length);
        }
        long frame = (long) num(src, line, f, 0, false);
        long time = (long) num(src, line, f, 1, false);
        String tr = f[2].strip();
        if (!tr.equals("0") && !tr.equals("1")) {
            throw new GisDataException(src + ":" + line + ":" + column(f, 2) + ": 'tracked' must be 0 or 1, found '" + tr + "'");
        }
        if (tr.equals("0")) {
            return TrackPoint.lost(frame, time);
        }
        double[] v = new double[7];
        for (int i = 0; i < 7; i++) {
            v[i] = num(src, line, f, 3 + i, true);
        }
        List<Integer> markers = new ArrayList<>();
        String m = f[10].strip();
        if (!m.isEmpty()) {
            for (String id : m.split(";")) {
                try {
                    markers.add(Integer.parseInt(id.strip()));
                } catch (NumberFormatException e) {
                    throw new GisDataException(src + ":" + line + ":" + column(f, 10) + ": marker id '" + id + "' is not a number");
                }
            }
        }
        return new TrackPoint(frame, time, true, v[0], v[1], v[2], v[3], v[4], v[5], v[6], markers);
    }

    private static double num(String src, int line, String[] f, int i, boolean real) throws GisDataException {
        String s = f[i].strip();
        try {
            double d = real ? Double.parseDouble(s) : Long.parseLong(s);
            if (!Double.isFinite(d)) {
                throw new NumberFormatException();
            }
            return d;
        } catch (NumberFormatException e) {
            throw new GisDataException(src + ":" + line + ":" + column(f, i) + ": field '" + HEADER.split(",")[i]
                    + "' is not a " + (real ? "number" : "whole number") + ": '" + s + "'");
        }
    }

    /** 1-based character column of field i. */
    private static int column(String[] f, int i) {
        int c = 1;
        for (int k = 0; k < i; k++) {
            c += f[k].length() + 1;
        }
        return c;
    }
}
