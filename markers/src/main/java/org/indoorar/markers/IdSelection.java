package org.indoorar.markers;

import java.util.Set;
import java.util.TreeSet;

/** A list of marker ids as typed on the command line: {@code 3,5-9}. */
public final class IdSelection {

    /** The most ids one selection may name (a range like 0-2000000000 is refused, not expanded). */
    public static final int MAX_IDS = 100_000;

    private IdSelection() {
    }

    /**
     * The ids of {@code text}: comma-separated ids and ranges {@code a-b} (both ends included).
     *
     * @throws IllegalArgumentException naming the part that is not an id or a range
     */
    public static Set<Integer> parse(String text) {
        Set<Integer> out = new TreeSet<>();
        for (String part : text.split(",", -1)) {
            String p = part.trim();
            if (p.isEmpty()) {
                throw new IllegalArgumentException("empty id in '" + text + "'");
            }
            int dash = p.indexOf('-', 1);
            try {
                int a;
                int b;
                if (dash > 0) {
                    a = Integer.parseInt(p.substring(0, dash).trim());
                    b = Integer.parseInt(p.substring(dash + 1).trim());
                } else {
                    a = Integer.parseInt(p);
                    b = a;
                }
                if (a < 0 || b < a) {
                    throw new IllegalArgumentException("'" + p + "' is not an id or a range low-high of ids");
                }
                if ((long) b - a + 1 + out.size() > MAX_IDS) {
                    throw new IllegalArgumentException("'" + p + "' names more than " + MAX_IDS + " ids");
                }
                for (int i = a; i <= b; i++) {
                    out.add(i);
                }
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("'" + p + "' is not an id or a range low-high of ids");
            }
        }
        return out;
    }
}
