package org.indoorar.markers.sheet;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.placement.MarkerPlacement;

/**
 * The pasting instructions printed under a marker, from what the library holds about it.
 *
 * <p>The library keeps the marker's centre, normal, up direction and the reference edge's direction V
 * (DirectionVector), not the edge's points. When the marker's Note holds them as
 * {@code P2=E,N,H P3=E,N,H} (world coordinates, metres), the instructions are the configuration's
 * (Phase 3: the angle alpha at P2, the distance d2, which way is up) from {@link MarkerPlacement};
 * otherwise they say where the centre goes, which way the marker faces and which way its arrow points.
 */
public final class PastingNotes {

    private static final String NUM = "([-+]?[0-9]*\\.?[0-9]+(?:[eE][-+]?[0-9]+)?)";
    private static final Pattern POINT = Pattern.compile("(P[23])\\s*=\\s*\\(?\\s*" + NUM + "\\s*,\\s*" + NUM
            + "\\s*,\\s*" + NUM + "\\s*\\)?");

    private PastingNotes() {
    }

    /** The placement the marker's note describes (P2 and P3), when it holds both and they make sense. */
    public static Optional<MarkerPlacement> placement(MarkerEntry m) {
        if (m.note() == null) {
            return Optional.empty();
        }
        Vec3 p2 = null;
        Vec3 p3 = null;
        Matcher x = POINT.matcher(m.note());
        while (x.find()) {
            Vec3 p = new Vec3(Double.parseDouble(x.group(2)), Double.parseDouble(x.group(3)),
                    Double.parseDouble(x.group(4)));
            if (x.group(1).equals("P2")) {
                p2 = p;
            } else {
                p3 = p;
            }
        }
        if (p2 == null || p3 == null) {
            return Optional.empty();
        }
        try {
            return Optional.of(MarkerPlacement.compute(m.location(), m.normal(), p2, p3));
        } catch (IllegalArgumentException e) {
            return Optional.empty();
        }
    }

    /** The paragraphs printed under the marker. */
    public static List<String> paragraphs(MarkerLibrary library, MarkerEntry m) {
        List<String> out = new ArrayList<>();
        Vec3 c = m.location();
        out.add(String.format(Locale.ROOT, "Centre at E %.3f, N %.3f, H %.3f m (%s). %s", c.x(), c.y(), c.z(),
                library.crs(), facing(m.normal())));
        Optional<MarkerPlacement> p = placement(m);
        if (p.isPresent()) {
            for (String line : p.get().instructions("marker " + m.markerId(), m.sideMm()).split("\\R")) {
                if (!line.isBlank() && !line.startsWith("Pasting")) {
                    out.add(line.strip());
                }
            }
        } else {
            out.add("Paste it with the arrow pointing " + arrow(m.up()) + ".");
            Vec3 v = m.direction();
            if (v.length() > 1e-9) {
                out.add(String.format(Locale.ROOT,
                        "The arrow runs parallel to the reference edge V = (%.3f, %.3f, %.3f).", v.x(), v.y(), v.z()));
            }
        }
        return out;
    }

    /** Which way a surface with this normal faces, in words. */
    static String facing(Vec3 n) {
        if (n.z() > 0.9) {
            return "It lies face up (a floor or a table).";
        }
        if (n.z() < -0.9) {
            return "It faces down (a ceiling).";
        }
        return "The wall faces " + compass(n) + ".";
    }

    static String arrow(Vec3 up) {
        if (up.z() > 0.9) {
            return "straight up the wall";
        }
        if (up.z() < -0.9) {
            return "straight down";
        }
        String s = compass(up);
        if (up.z() > 0.2) {
            return s + " and upward";
        }
        if (up.z() < -0.2) {
            return s + " and downward";
        }
        return s;
    }

    private static final String[] POINTS = {"north", "north-east", "east", "south-east", "south", "south-west",
        "west", "north-west"};

    static String compass(Vec3 v) {
        double bearing = Math.toDegrees(Math.atan2(v.x(), v.y()));
        int i = (int) Math.floorMod(Math.round(bearing / 45.0), 8);
        return POINTS[i] + String.format(Locale.ROOT, " (bearing %.0f deg)", (bearing + 360) % 360);
    }
}
