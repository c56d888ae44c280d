package org.indoorar.app.campus;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.indoorar.common.error.InputException;
import org.indoorar.data.Records;

/**
 * A campus folder as {@code campus.properties} describes it: its name and CRS, its GIS layer, its
 * models (.glb, each with its optional {@code .placement} beside it), its marker library, its
 * camera intrinsics, its recorded walk with its truth, and its database seed. Paths in the file are
 * relative to the folder.
 *
 * <p>Required: {@code name}, and for a campus to show ({@link #open}) {@code models}
 * (comma-separated, at least one) and {@code library}. Optional: {@code crs}, {@code gis}, {@code camera}, {@code walk}, {@code walk.truth},
 * {@code records} (default {@code records} when that folder exists). A required file that is missing
 * is bad input naming the line of its key; an optional one that is missing is reported as absent
 * by its accessor ({@link #walkIfPresent()}, say), since the walk is made on first use.
 */
public record Campus(Path folder, String name, String crs, Path gis, List<Path> models, Path library, Path camera,
                     Path walk, Path walkTruth, Path records) {

    /** The file that describes a campus folder. */
    public static final String FILE = "campus.properties";

    public Campus {
        models = List.copyOf(models);
    }

    /**
     * Reads {@code DIR/campus.properties} of a campus to show: its name, models and library are
     * required.
     *
     * @throws InputException naming the file and line when the folder is no campus or a file it names is missing
     */
    public static Campus open(Path folder) throws InputException {
        return parse(folder, true);
    }

    /**
     * Reads {@code DIR/campus.properties} for its records, layer or name alone (the database import,
     * the map sheet): only the name is required; a file that is named must still exist.
     *
     * @throws InputException naming the file and line when the folder is no campus or a file it names is missing
     */
    public static Campus read(Path folder) throws InputException {
        return parse(folder, false);
    }

    private static Campus parse(Path folder, boolean toShow) {
        Path file = folder.resolve(FILE);
        if (!Files.isRegularFile(file)) {
            throw new InputException(folder, "not a campus folder: it has no " + FILE);
        }
        Map<String, Entry> props = properties(file);
        String name = required(props, file, "name").value();
        List<Path> models = new ArrayList<>();
        Entry modelsEntry = toShow ? required(props, file, "models") : props.get("models");
        if (modelsEntry != null) {
            for (String m : modelsEntry.value().split(",")) {
                if (!m.isBlank()) {
                    models.add(existing(folder, file, modelsEntry.line(), "models", m.strip()));
                }
            }
            if (toShow && models.isEmpty()) {
                throw new InputException(file, modelsEntry.line(), 0,
                        "models: no model named (a comma-separated list of .glb files)");
            }
        }
        if (toShow) {
            required(props, file, "library");
        }
        Path library = optionalExisting(folder, file, props, "library");
        Path gis = optionalExisting(folder, file, props, "gis");
        Path camera = optionalExisting(folder, file, props, "camera");
        Path walk = optionalPath(folder, props, "walk");
        Path truth = optionalPath(folder, props, "walk.truth");
        Path records = optionalPath(folder, props, "records");
        if (records == null && Files.isDirectory(folder.resolve("records"))) {
            records = folder.resolve("records");
        }
        String crs = props.containsKey("crs") ? props.get("crs").value() : null;
        return new Campus(folder, name, crs, gis, models, library, camera, walk, truth, records);
    }

    /** True when {@code folder} has a campus.properties. */
    public static boolean isCampus(Path folder) {
        return Files.isRegularFile(folder.resolve(FILE));
    }

    /**
     * The bundled sample campus: {@code data/sample/campus} under the application's home (the
     * {@code indoorar.home} system property the launcher sets), else under the working folder or
     * one of its parents.
     */
    public static Optional<Path> bundledSample() {
        String home = System.getProperty("indoorar.home");
        if (home != null && !home.isBlank()) {
            Path p = Path.of(home).resolve("data/sample/campus");
            if (isCampus(p)) {
                return Optional.of(p);
            }
        }
        for (Path d = Path.of("").toAbsolutePath(); d != null; d = d.getParent()) {
            Path p = d.resolve("data/sample/campus");
            if (isCampus(p)) {
                return Optional.of(p);
            }
        }
        return Optional.empty();
    }

    /** The recorded walk video when it has been made. */
    public Optional<Path> walkIfPresent() {
        return Optional.ofNullable(walk).filter(Files::isRegularFile);
    }

    /** The walk's ground truth (a pose CSV) when there is one. */
    public Optional<Path> walkTruthIfPresent() {
        return Optional.ofNullable(walkTruth).filter(Files::isRegularFile);
    }

    /** The records folder (the database seed) when there is one. */
    public Optional<Path> recordsIfPresent() {
        return Optional.ofNullable(records).filter(Files::isDirectory);
    }

    /** The camera intrinsics file when the campus names one. */
    public Optional<Path> cameraIfPresent() {
        return Optional.ofNullable(camera);
    }

    /** The site the campus's records belong to: the folder's name as its id, with the campus's name and CRS. */
    public Records.Site site() {
        Path fileName = folder.toAbsolutePath().normalize().getFileName();
        return new Records.Site(fileName == null ? "site" : fileName.toString(), name, crs);
    }

    /** The GIS layer when the campus names one. */
    public Optional<Path> gisIfPresent() {
        return Optional.ofNullable(gis);
    }

    private record Entry(String value, int line) {
    }

    /** key=value lines; # and ! comments; no continuation lines (none of the keys needs one). */
    private static Map<String, Entry> properties(Path file) {
        List<String> lines;
        try {
            lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new InputException(file, "cannot read: " + e.getMessage(), e);
        }
        Map<String, Entry> out = new LinkedHashMap<>();
        for (int i = 0; i < lines.size(); i++) {
            String l = lines.get(i).strip();
            if (l.isEmpty() || l.startsWith("#") || l.startsWith("!")) {
                continue;
            }
            int eq = l.indexOf('=');
            if (eq <= 0) {
                throw new InputException(file, i + 1, 1, "expected key=value, found \"" + l + "\"");
            }
            String key = l.substring(0, eq).strip();
            if (out.containsKey(key)) {
                throw new InputException(file, i + 1, 1, key + " is given twice (first on line " + out.get(key).line() + ")");
            }
            out.put(key, new Entry(l.substring(eq + 1).strip(), i + 1));
        }
        return out;
    }

    private static Entry required(Map<String, Entry> props, Path file, String key) {
        Entry e = props.get(key);
        if (e == null || e.value().isEmpty()) {
            throw new InputException(file, e == null ? 0 : e.line(), 0, key + " is missing (a campus names its " + key + ")");
        }
        return e;
    }

    private static Path existing(Path folder, Path file, int line, String key, String value) {
        Path p = folder.resolve(value);
        if (!Files.isRegularFile(p)) {
            throw new InputException(file, line, 0, key + ": " + value + ": no such file in " + folder);
        }
        return p;
    }

    private static Path optionalExisting(Path folder, Path file, Map<String, Entry> props, String key) {
        Entry e = props.get(key);
        return e == null || e.value().isEmpty() ? null : existing(folder, file, e.line(), key, e.value());
    }

    private static Path optionalPath(Path folder, Map<String, Entry> props, String key) {
        Entry e = props.get(key);
        return e == null || e.value().isEmpty() ? null : folder.resolve(e.value());
    }
}
