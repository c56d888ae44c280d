package org.indoorar.scene.vrml;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The files a conversion may read through URLs (Inline, ImageTexture): those under the scene's
 * folder (the folder of the file given to the conversion, its subfolders included) or under an
 * allowed root ({@link ConvertOptions#allowedRoots()}). A URL is resolved against the folder of
 * the file that names it; an absolute path, a {@code ../} that climbs out, a {@code file:} URL or
 * a symbolic link that leads elsewhere is refused before anything is opened, so no byte of a
 * refused file reaches the .glb or a message. URLs with another scheme (http, https, ftp, urn...)
 * are not read at all.
 */
final class LocalFiles {

    private static final Pattern SCHEME = Pattern.compile("^([A-Za-z][A-Za-z0-9+.-]+):");

    /** What a URL names. */
    enum Kind {
        /** A readable local file inside the allowed folders: {@link Target#path()}. */
        LOCAL,
        /** Not a local file (http:, urn:...): not read. */
        REMOTE,
        /** A local file outside the allowed folders: refused, not opened. */
        REFUSED,
        /** No such regular file (or not a usable path). */
        MISSING
    }

    /**
     * A resolved URL.
     *
     * @param kind what it names
     * @param path the file's real path, for {@link Kind#LOCAL}; else null
     */
    record Target(Kind kind, Path path) {
    }

    private final Path sceneFolder;
    private final List<Path> roots = new ArrayList<>();
    private final List<Path> realRoots = new ArrayList<>();

    /** The folders a conversion of {@code sceneFile} (null for text: the current folder) may read. */
    LocalFiles(Path sceneFile, List<Path> allowedRoots) {
        Path folder = sceneFile == null ? null : sceneFile.toAbsolutePath().normalize().getParent();
        sceneFolder = folder != null ? folder : Path.of("").toAbsolutePath();
        add(sceneFolder);
        for (Path r : allowedRoots) {
            add(r.toAbsolutePath().normalize());
        }
    }

    private void add(Path root) {
        roots.add(root);
        try {
            realRoots.add(root.toRealPath());
        } catch (IOException e) {
            // a folder that does not exist holds no file to read
        }
    }

    /**
     * Resolves {@code url} as named in {@code namingFile} (null: the scene's folder); with
     * {@code dropFragment}, a {@code #name} part is ignored (Inline URLs may name a Viewpoint).
     */
    Target resolve(String url, Path namingFile, boolean dropFragment) {
        String u = url.trim();
        Matcher m = SCHEME.matcher(u);
        if (m.find()) {
            if (!m.group(1).equalsIgnoreCase("file")) {
                return new Target(Kind.REMOTE, null);
            }
            u = u.substring(m.end());
            if (u.startsWith("//")) {
                int slash = u.indexOf('/', 2);
                String host = slash < 0 ? u.substring(2) : u.substring(2, slash);
                if (!host.isEmpty() && !host.equalsIgnoreCase("localhost")) {
                    return new Target(Kind.REMOTE, null);
                }
                u = slash < 0 ? "" : u.substring(slash);
            }
        }
        if (dropFragment) {
            int hash = u.indexOf('#');
            if (hash >= 0) {
                u = u.substring(0, hash);
            }
        }
        if (u.isEmpty()) {
            return new Target(Kind.MISSING, null);
        }
        Path base = namingFile == null ? null : namingFile.toAbsolutePath().normalize().getParent();
        Path p;
        try {
            p = (base == null ? sceneFolder : base).resolve(u).toAbsolutePath().normalize();
        } catch (InvalidPathException e) {
            return new Target(Kind.MISSING, null);
        }
        if (!under(p, roots)) {
            return new Target(Kind.REFUSED, null);
        }
        if (!Files.isRegularFile(p)) {
            return new Target(Kind.MISSING, null);
        }
        Path real;
        try {
            real = p.toRealPath();
        } catch (IOException e) {
            return new Target(Kind.MISSING, null);
        }
        if (!under(real, realRoots)) {
            return new Target(Kind.REFUSED, null); // a link out of the allowed folders
        }
        return new Target(Kind.LOCAL, real);
    }

    private static boolean under(Path p, List<Path> folders) {
        for (Path f : folders) {
            if (p.startsWith(f)) {
                return true;
            }
        }
        return false;
    }

    /** The warning for a refused URL: names the URL as written, never anything of the file. */
    static String refused(String what, String url) {
        return what + " \"" + url + "\": outside the scene's folder and the allowed roots, not read";
    }
}
