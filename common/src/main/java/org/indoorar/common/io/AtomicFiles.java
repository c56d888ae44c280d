package org.indoorar.common.io;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryIteratorException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import java.time.Instant;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.indoorar.common.error.InputException;

/**
 * Writing files so that a half-written output never replaces a good one: write to a temporary
 * file in the same folder, then move it over the target in one step. Every module writes its
 * files this way.
 *
 * <p><b>What may be written.</b> The target must be a regular file or a path where nothing is
 * yet. A folder, a device ({@code /dev/null}), a named pipe, a socket is bad input: an
 * {@link InputException} naming the path and what it is, before anything is written (a move
 * would replace the device or pipe with a regular file, even {@code /dev/null} when run as
 * root). A symbolic link is followed, link after link: the file it points to is replaced (or
 * created) and the link stays a link; a link to a device is refused like the device.
 *
 * <p><b>Temporary files</b> are named {@code .NAME-PID-RANDOM.part.EXT} beside the target
 * {@code NAME.EXT}, with the id of the writing process. Every temporary file not yet committed is
 * remembered and deleted by one shutdown hook, so a run ended by Ctrl-C, SIGTERM or
 * {@code System.exit} leaves none and keeps the old output. A run the JVM cannot see end
 * (kill -9, a crash, a power cut) leaves its temporary file; the next write to the same target
 * sweeps it: a temporary file of this naming is stale when no process of its id is alive, or when
 * the process of that id started after the file was last written (the id was reused). The
 * temporary files of this process and of other live writers are never touched. (Files of the
 * older naming {@code .NAME-RANDOM.part.EXT}, without a process id, are swept once they are a day
 * old.) Process ids are those of this machine: two machines writing the same target in a shared
 * folder at the same time are not supported.
 */
public final class AtomicFiles {

    /** How many symbolic links are followed before the target counts as a loop (Linux's limit). */
    static final int MAX_LINKS = 40;

    /** A temporary file of the older naming (no process id) is stale after this long untouched. */
    static final Duration OLD_NAMING_STALE_AFTER = Duration.ofHours(24);

    /** Slack for comparing a process's start time (second precision on Linux) with a file's time. */
    private static final Duration START_TIME_SLACK = Duration.ofSeconds(2);

    private static final long PID = ProcessHandle.current().pid();
    private static final Pattern WITH_PID = Pattern.compile("(\\d+)-\\d+");
    private static final Pattern WITHOUT_PID = Pattern.compile("\\d+");

    /** Temporary files created and not yet committed or discarded: the shutdown hook deletes them. */
    private static final Set<Path> LIVE = ConcurrentHashMap.newKeySet();
    private static final Object HOOK_LOCK = new Object();
    private static boolean hookInstalled;
    private static volatile boolean shuttingDown;

    private AtomicFiles() {
    }

    /** What writes the content into the temporary file. */
    @FunctionalInterface
    public interface Writer {
        void write(Path temp) throws IOException;
    }

    /**
     * The file that writing {@code target} will replace or create: the target itself, or where its
     * symbolic links lead. Call it to refuse a bad output path before long work; the writing
     * methods call it again.
     *
     * @throws InputException when the target (or what its links lead to) exists and is not a
     *                        regular file, or its links loop
     */
    public static Path checkTarget(Path target) throws InputException {
        Path p = target.toAbsolutePath();
        for (int links = 0; ; links++) {
            BasicFileAttributes a;
            try {
                a = Files.readAttributes(p, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
            } catch (NoSuchFileException e) {
                return p; // a new path
            } catch (IOException e) {
                return p; // cannot look (a parent that is a file, permissions): writing will say why
            }
            if (a.isRegularFile()) {
                return p;
            }
            if (!a.isSymbolicLink()) {
                String what = kind(p, a);
                throw new InputException(target, (links == 0 ? "is " + what : "is a symbolic link to " + p + ", " + what)
                        + ", not a regular file: output is written only to a regular file or a new path");
            }
            if (links >= MAX_LINKS) {
                throw new InputException(target, "is a symbolic link that leads through more than " + MAX_LINKS
                        + " links (a loop?): output is written only to a regular file or a new path");
            }
            try {
                p = p.resolveSibling(Files.readSymbolicLink(p));
            } catch (IOException e) {
                return p;
            }
        }
    }

    /** What a file that is not a regular file is, in words. */
    private static String kind(Path p, BasicFileAttributes a) {
        if (a.isDirectory()) {
            return "a folder";
        }
        try {
            int type = (Integer) Files.getAttribute(p, "unix:mode", LinkOption.NOFOLLOW_LINKS) & 0170000;
            switch (type) {
                case 0020000: return "a character device";
                case 0060000: return "a block device";
                case 0010000: return "a named pipe (FIFO)";
                case 0140000: return "a socket";
                default: break;
            }
        } catch (UnsupportedOperationException | IllegalArgumentException | ClassCastException | IOException e) {
            // no unix view: say what is known
        }
        return "a device, pipe or socket";
    }

    /**
     * A fresh temporary file beside {@code target} (beside the file its links lead to) whose name
     * ends like the target's (so tools that choose a format by extension, like OpenCV's
     * VideoWriter, still do so). The caller moves it with {@link #commit(Path, Path)} or deletes it
     * with {@link #discard(Path)}; if the JVM ends first, the shutdown hook deletes it. Stale
     * temporary files of earlier runs beside the target are swept first.
     *
     * @throws InputException when the target is not a regular file or a new path ({@link #checkTarget})
     */
    public static Path tempBeside(Path target) throws IOException {
        Path real = checkTarget(target);
        Path dir = real.getParent();
        Files.createDirectories(dir);
        Naming naming = Naming.of(real);
        sweepStale(dir, naming);
        Path temp = Files.createTempFile(dir, naming.prefix + PID + "-", naming.suffix);
        remember(temp, target);
        // a temporary file is private (rw-------); the finished file gets the target's permissions, or
        // those of an ordinary new file (rw-r--r--)
        try {
            Set<PosixFilePermission> perms = Files.exists(real) ? Files.getPosixFilePermissions(real)
                    : PosixFilePermissions.fromString("rw-r--r--");
            Files.setPosixFilePermissions(temp, perms);
        } catch (UnsupportedOperationException | IOException ignored) {
            // not a POSIX file system: keep the default
        }
        return temp;
    }

    /**
     * Moves {@code temp} over {@code target} (over the file its links lead to) atomically where the
     * file system can. On failure the temporary file is left for the caller to discard.
     */
    public static void commit(Path temp, Path target) throws IOException {
        Path real = checkTarget(target);
        try {
            Files.move(temp, real, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(temp, real, StandardCopyOption.REPLACE_EXISTING);
        }
        LIVE.remove(temp);
    }

    /** Deletes a temporary file that will not be committed (best effort: a leftover is swept later). */
    public static void discard(Path temp) {
        try {
            Files.deleteIfExists(temp);
            LIVE.remove(temp);
        } catch (IOException ignored) {
            // left for the shutdown hook or the next write's sweep
        }
    }

    /** Writes {@code target} through a temporary file; on any failure the target is untouched. */
    public static void write(Path target, Writer writer) throws IOException {
        Path temp = tempBeside(target);
        boolean done = false;
        try {
            writer.write(temp);
            commit(temp, target);
            done = true;
        } finally {
            if (!done) {
                discard(temp);
            }
        }
    }

    // ---------------------------------------------------------------- exit and sweep

    private static void remember(Path temp, Path target) throws IOException {
        synchronized (HOOK_LOCK) {
            if (!hookInstalled) {
                try {
                    Runtime.getRuntime().addShutdownHook(new Thread(AtomicFiles::deleteLive, "indoorar-temporary-files"));
                    hookInstalled = true;
                } catch (IllegalStateException e) {
                    shuttingDown = true;
                }
            }
        }
        // a caller that deleted its temporary file itself leaves its name here: forget those
        LIVE.removeIf(p -> !Files.exists(p, LinkOption.NOFOLLOW_LINKS));
        LIVE.add(temp);
        if (shuttingDown) {
            discard(temp);
            throw new IOException(target + ": not written: the program is ending");
        }
    }

    /** The shutdown hook: every temporary file not committed goes, so the old outputs stay as they were. */
    private static void deleteLive() {
        shuttingDown = true;
        for (Path temp : LIVE) {
            try {
                Files.deleteIfExists(temp);
            } catch (IOException ignored) {
                // best effort: the next write to the target sweeps it
            }
        }
        LIVE.clear();
    }

    /** The temporary file names of one target: {@code prefix + "PID-RANDOM" + suffix}. */
    private record Naming(String prefix, String suffix) {
        static Naming of(Path real) {
            String name = real.getFileName().toString();
            int dot = name.lastIndexOf('.');
            String ext = dot > 0 ? name.substring(dot) : ".tmp";
            return new Naming("." + (dot > 0 ? name.substring(0, dot) : name) + "-", ".part" + ext);
        }

        /** The part between prefix and suffix, or null when the name is not of this target. */
        String middle(String name) {
            if (name.length() <= prefix.length() + suffix.length() || !name.startsWith(prefix) || !name.endsWith(suffix)) {
                return null;
            }
            return name.substring(prefix.length(), name.length() - suffix.length());
        }
    }

    /** Deletes the stale temporary files of the target named by {@code naming} in {@code dir}. */
    private static void sweepStale(Path dir, Naming naming) {
        try (DirectoryStream<Path> files = Files.newDirectoryStream(dir,
                f -> naming.middle(f.getFileName().toString()) != null)) {
            for (Path f : files) {
                try {
                    BasicFileAttributes a = Files.readAttributes(f, BasicFileAttributes.class, LinkOption.NOFOLLOW_LINKS);
                    if (a.isRegularFile() && !LIVE.contains(f) && isStale(naming.middle(f.getFileName().toString()),
                            a.lastModifiedTime())) {
                        Files.deleteIfExists(f);
                    }
                } catch (IOException ignored) {
                    // gone already, or not ours to delete
                }
            }
        } catch (IOException | DirectoryIteratorException ignored) {
            // the sweep is a courtesy; writing goes on
        }
    }

    /** Whether a temporary file, by the middle of its name and its last write, belongs to no live writer. */
    static boolean isStale(String middle, FileTime lastModified) {
        Matcher m = WITH_PID.matcher(middle);
        if (m.matches()) {
            long pid;
            try {
                pid = Long.parseLong(m.group(1));
            } catch (NumberFormatException e) {
                return false;
            }
            if (pid == PID) {
                return false;
            }
            Optional<ProcessHandle> writer = ProcessHandle.of(pid);
            if (writer.isEmpty() || !writer.get().isAlive()) {
                return true;
            }
            Optional<Instant> started = writer.get().info().startInstant();
            return started.isPresent() && started.get().isAfter(lastModified.toInstant().plus(START_TIME_SLACK));
        }
        if (WITHOUT_PID.matcher(middle).matches()) {
            return lastModified.toInstant().isBefore(Instant.now().minus(OLD_NAMING_STALE_AFTER));
        }
        return false;
    }
}
