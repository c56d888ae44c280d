package org.indoorar.config.library.legacy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.BoundedInput;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryException;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.config.library.Problem;

/**
 * Imports marker libraries written for the thesis's program into format 2.
 *
 * <p>Reads (a) files in the thesis's XSD form (Figure 3.10: 3D values as attributes x, y, z) and
 * (b) the Appendix A example as printed: 3D values as child elements {@code <x>}, the shorthand end
 * tag {@code </>}, and the spellings {@code AbosoluteLocationInWorld} / {@code AbbsoluteLocationInWorld}.
 *
 * <p>Axes: the thesis's files are in Java3D axes (x = Easting, y = height, z = -Northing); format 2
 * is (Easting, Northing, height). Points, directions and translations map as
 * (x, y, z) -> (x, -z, y); rotation angles about the Java3D axes map to angles about the world axes
 * (E: x, N: -z, H: y); scale factors are permuted the same way without the sign.
 *
 * <p>Ids: each PatternFileName becomes an ArUco id, in file order from 0, or from an id map; the
 * pattern file name is kept in the marker's Note so the printed patterns can be matched. A legacy
 * Scale of 0, 0, 0 means "unset": a warning, and 1 is used.
 *
 * <p>A file is read once, as UTF-8, at most {@link #MAX_FILE_BYTES}; a DOCTYPE is refused.
 */
public final class LegacyImporter {

    /** The imported library and the warnings met on the way (file, line, marker, what). */
    public record Result(MarkerLibrary library, List<Problem> warnings) {
        public Result {
            warnings = List.copyOf(warnings);
        }
    }

    /** The largest legacy marker file read: 4 MiB, as for a library ({@link MarkerLibraryXml#MAX_FILE_BYTES}). */
    public static final int MAX_FILE_BYTES = MarkerLibraryXml.MAX_FILE_BYTES;

    /** The largest id map read: 1 MiB (a line a marker). */
    public static final int MAX_ID_MAP_BYTES = 1 << 20;

    private final ArucoDictionary dictionary;
    private final String crs;
    private final Map<String, Integer> idMap;

    /**
     * @param dictionary the dictionary the new ids belong to
     * @param crs        the CRS of the legacy coordinates (the thesis used MTM zone 8: EPSG:32188)
     * @param idMap      pattern file name (whole, or its last path segment) to ArUco id; empty to number
     *                   the markers in order
     */
    public LegacyImporter(ArucoDictionary dictionary, String crs, Map<String, Integer> idMap) {
        this.dictionary = dictionary;
        this.crs = crs;
        this.idMap = Map.copyOf(idMap);
    }

    /** An importer with the defaults: DICT_4X4_50, EPSG:32188, ids in order. */
    public static LegacyImporter withDefaults() {
        return new LegacyImporter(ArucoDictionary.DEFAULT, MarkerLibrary.DEFAULT_CRS, Map.of());
    }

    /**
     * Reads an id map file: one {@code pattern = id} per line ({@code #} starts a comment); the
     * pattern is a whole PatternFileName or its last path segment.
     */
    public static Map<String, Integer> readIdMap(Path file) throws MarkerLibraryException {
        List<String> lines;
        try {
            lines = BoundedInput.readUtf8(file, MAX_ID_MAP_BYTES, "an id map").lines().toList();
        } catch (InputException e) {
            throw new MarkerLibraryException(new Problem(file, e.line(), e.column(), null, e.problem()), e);
        } catch (java.nio.file.NoSuchFileException e) {
            throw new MarkerLibraryException(new Problem(file, 0, 0, null, "cannot read the id map: no such file"), e);
        } catch (IOException e) {
            throw new MarkerLibraryException(new Problem(file, 0, 0, null, "cannot read the id map: " + e.getMessage()), e);
        }
        Map<String, Integer> map = new HashMap<>();
        List<Problem> problems = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i).replaceFirst("#.*", "").trim();
            if (l.isEmpty()) {
                continue;
            }
            int eq = l.lastIndexOf('=');
            if (eq <= 0) {
                problems.add(new Problem(file, i + 1, 1, null, "expected 'pattern = id', got '" + l + "'"));
                continue;
            }
            String key = l.substring(0, eq).trim();
            try {
                int id = Integer.parseInt(l.substring(eq + 1).trim());
                if (map.put(key, id) != null) {
                    problems.add(new Problem(file, i + 1, 1, null, "the pattern '" + key + "' is mapped twice"));
                }
            } catch (NumberFormatException e) {
                problems.add(new Problem(file, i + 1, eq + 2, null, "'" + l.substring(eq + 1).trim() + "' is not a whole number"));
            }
        }
        if (!problems.isEmpty()) {
            throw new MarkerLibraryException(problems);
        }
        return map;
    }

    /** Imports a legacy file. */
    public Result importFile(Path file) throws MarkerLibraryException {
        if (file == null || file.toString().isBlank()) {
            throw new MarkerLibraryException(List.of(new Problem(null, 0, 0, null, "no file name given")));
        }
        if (Files.isDirectory(file)) {
            throw new MarkerLibraryException(List.of(new Problem(file, 0, 0, null, "is a directory, not a marker file")));
        }
        byte[] bytes;
        try {
            bytes = BoundedInput.readAllBytes(file, MAX_FILE_BYTES, "a marker file");
        } catch (InputException e) {
            throw new MarkerLibraryException(new Problem(file, e.line(), e.column(), null, e.problem()), e);
        } catch (java.nio.file.NoSuchFileException e) {
            throw new MarkerLibraryException(List.of(new Problem(file, 0, 0, null, "no such file")));
        } catch (IOException e) {
            throw new MarkerLibraryException(new Problem(file, 0, 0, null, "cannot be read: " + e.getMessage()), e);
        }
        return importBytes(file, bytes);
    }

    /** Imports the bytes of a legacy file; {@code file} names it in messages. */
    Result importBytes(Path file, byte[] bytes) throws MarkerLibraryException {
        String text;
        try {
            text = BoundedInput.decodeUtf8(file, bytes);
        } catch (InputException e) {
            throw new MarkerLibraryException(new Problem(file, e.line(), e.column(), null, e.problem()), e);
        }
        if (text.isBlank()) {
            throw new MarkerLibraryException(List.of(new Problem(file, 1, 1, null, "the file is empty")));
        }
        LooseXml.Element root;
        try {
            root = LooseXml.parse(text);
        } catch (LooseXml.SyntaxError e) {
            throw new MarkerLibraryException(List.of(new Problem(file, e.line, e.column, null, e.getMessage())));
        }
        if (!root.name().equals("MarkerLibrary")) {
            throw new MarkerLibraryException(List.of(new Problem(file, root.line(), root.column(), null,
                    "the root element must be MarkerLibrary, found " + root.name())));
        }
        return convert(file, root);
    }

    private Result convert(Path file, LooseXml.Element root) throws MarkerLibraryException {
        List<Problem> problems = new ArrayList<>();
        List<Problem> warnings = new ArrayList<>();
        List<MarkerEntry> entries = new ArrayList<>();
        Set<Integer> used = new HashSet<>();
        List<LooseXml.Element> markers = root.children("Marker");
        if (markers.isEmpty()) {
            problems.add(new Problem(file, root.line(), root.column(), null, "the library holds no Marker element"));
        }
        int next = 0;
        for (int i = 0; i < markers.size(); i++) {
            LooseXml.Element m = markers.get(i);
            String name = "marker #" + (i + 1);
            int before = problems.size();
            Ctx c = new Ctx(file, name, problems);

            Optional<LooseXml.Element> pattern = m.child("PatternFileName");
            Optional<LooseXml.Element> explicitId = m.child("MarkerId");
            int id;
            String note = null;
            if (explicitId.isPresent()) {
                id = (int) c.number(explicitId.get(), "MarkerId");
            } else if (pattern.isPresent()) {
                String p = pattern.get().text();
                note = "legacy pattern: " + p;
                Integer mapped = idMap.get(p);
                if (mapped == null) {
                    mapped = idMap.get(p.replaceFirst(".*[/\\\\]", ""));
                }
                if (mapped == null && !idMap.isEmpty()) {
                    problems.add(new Problem(file, pattern.get().line(), pattern.get().column(), name,
                            "the pattern '" + p + "' is not in the id map"));
                    mapped = -1;
                } else if (mapped == null) {
                    while (used.contains(next)) {
                        next++;
                    }
                    mapped = next++;
                }
                id = mapped;
            } else {
                problems.add(new Problem(file, m.line(), m.column(), name, "neither PatternFileName nor MarkerId is given"));
                id = -1;
            }
            if (id >= 0 && !used.add(id)) {
                problems.add(new Problem(file, m.line(), m.column(), name, "ArUco id " + id + " is given twice"));
            }
            if (id >= 0 && !dictionary.isValidId(id)) {
                problems.add(new Problem(file, m.line(), m.column(), name, "ArUco id " + id + " is not in " + dictionary
                        + " (ids 0 to " + (dictionary.size() - 1) + ")"));
            }
            name = name + " (id " + id + ")";
            final Ctx c2 = new Ctx(file, name, problems);

            String link = m.child("LinkID").map(LooseXml.Element::text).orElse(null);
            if (link == null) {
                problems.add(new Problem(file, m.line(), m.column(), name, "LinkID is missing"));
            }
            String caption = m.child("Caption").map(LooseXml.Element::text).orElse("");
            double side = c2.required(m, "PatternSideDimension").map(e -> c2.number(e, "PatternSideDimension")).orElse(Double.NaN);
            if (!(side > 0) && !Double.isNaN(side)) {
                problems.add(new Problem(file, m.line(), m.column(), name, "PatternSideDimension must be positive, got " + side));
            }
            Vec3 location = c2.required(m, "AbsoluteLocationInWorld", "AbbsoluteLocationInWorld", "AbosoluteLocationInWorld")
                    .map(e -> c2.vec(e)).map(LegacyImporter::fromJava3d).orElse(null);
            Vec3 normal = c2.required(m, "NormalVector").map(c2::vec).map(LegacyImporter::fromJava3d).orElse(null);
            Vec3 up = c2.required(m, "UpDirection").map(c2::vec).map(LegacyImporter::fromJava3d).orElse(null);
            Vec3 direction = m.child("DirectionVector").map(c2::vec).map(LegacyImporter::fromJava3d).orElse(Vec3.ZERO);
            Vec3 translation = m.child("Translation").map(c2::vec).map(LegacyImporter::fromJava3d).orElse(Vec3.ZERO);
            Vec3 rotation = m.child("Rotation").map(c2::vec).map(v -> new Vec3(v.x(), -v.z(), v.y())).orElse(Vec3.ZERO);
            Vec3 scale = Vec3.ONE;
            Optional<LooseXml.Element> se = m.child("Scale");
            if (se.isPresent()) {
                Vec3 s = c2.vec(se.get());
                if (s != null && s.x() == 0 && s.y() == 0 && s.z() == 0) {
                    warnings.add(new Problem(file, se.get().line(), se.get().column(), name,
                            "Scale 0, 0, 0 means unset in the thesis's files; using 1, 1, 1"));
                } else if (s != null) {
                    if (s.x() <= 0 || s.y() <= 0 || s.z() <= 0) {
                        problems.add(new Problem(file, se.get().line(), se.get().column(), name,
                                "Scale factors must be positive, got " + s));
                    }
                    scale = new Vec3(s.x(), s.z(), s.y());
                }
            }
            if (problems.size() > before) {
                continue;
            }
            try {
                entries.add(new MarkerEntry(id, link, caption, side, location, normal, up, direction, translation,
                        rotation, scale, note));
            } catch (IllegalArgumentException e) {
                problems.add(new Problem(file, m.line(), m.column(), name, e.getMessage()));
            }
        }
        if (!problems.isEmpty()) {
            throw new MarkerLibraryException(problems);
        }
        return new Result(new MarkerLibrary(crs, dictionary, entries), warnings);
    }

    /** Java3D axes (x = E, y = H, z = -N) to world (E, N, H). */
    static Vec3 fromJava3d(Vec3 v) {
        return new Vec3(v.x(), -v.z(), v.y());
    }

    /** Reading helpers that record problems with the marker's name. */
    private record Ctx(Path file, String marker, List<Problem> problems) {

        Optional<LooseXml.Element> required(LooseXml.Element m, String... names) {
            Optional<LooseXml.Element> e = m.child(names);
            if (e.isEmpty()) {
                problems.add(new Problem(file, m.line(), m.column(), marker, names[0] + " is missing"));
            }
            return e;
        }

        double number(LooseXml.Element e, String what) {
            return parse(e, e.text(), what);
        }

        private double parse(LooseXml.Element e, String text, String what) {
            try {
                double d = Double.parseDouble(text.trim());
                if (!Double.isFinite(d)) {
                    problems.add(new Problem(file, e.line(), e.column(), marker, what + " is " + d + "; it must be a finite number"));
                    return Double.NaN;
                }
                return d;
            } catch (NumberFormatException ex) {
                problems.add(new Problem(file, e.line(), e.column(), marker, what + " '" + text.trim() + "' is not a number"));
                return Double.NaN;
            }
        }

        /** A 3D value as attributes x, y, z or as child elements x, y, z; null (and a problem) when unreadable. */
        Vec3 vec(LooseXml.Element e) {
            double[] v = new double[3];
            String[] axes = {"x", "y", "z"};
            int before = problems.size();
            for (int k = 0; k < 3; k++) {
                String attr = e.attributes().get(axes[k]);
                Optional<LooseXml.Element> child = e.child(axes[k]);
                if (attr != null) {
                    v[k] = parse(e, attr, e.name() + " " + axes[k]);
                } else if (child.isPresent()) {
                    v[k] = parse(child.get(), child.get().text(), e.name() + " " + axes[k]);
                } else {
                    problems.add(new Problem(file, e.line(), e.column(), marker, e.name() + " has no " + axes[k]));
                }
            }
            return problems.size() > before ? null : new Vec3(v[0], v[1], v[2]);
        }
    }
}
