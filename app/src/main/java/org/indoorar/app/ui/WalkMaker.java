package org.indoorar.app.ui;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Makes a campus's walk video with {@code indoorar sample walk} in a child JVM (its own OpenGL
 * context, away from the window's), reporting its progress lines ("rendered 120/900 frames").
 * Worker thread: {@link #run} blocks until the child ends.
 */
public final class WalkMaker {

    private static final Pattern DONE = Pattern.compile("(\\d+)/(\\d+) frames");

    private final Path campus;
    private final Integer frames;
    private final Path out;
    private volatile Process process;

    /**
     * @param campus the campus folder
     * @param frames only the first frames (null: the whole walk)
     * @param out    where to write (null: the campus's walk.avi)
     */
    public WalkMaker(Path campus, Integer frames, Path out) {
        this.campus = campus;
        this.frames = frames;
        this.out = out;
    }

    /** The child's command line: this JVM's java and class path, the tool's arguments. */
    public List<String> command() {
        List<String> cmd = new ArrayList<>();
        cmd.add(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        String home = System.getProperty("indoorar.home");
        if (home != null) {
            cmd.add("-Dindoorar.home=" + home);
        }
        cmd.add("-cp");
        cmd.add(System.getProperty("surefire.test.class.path", System.getProperty("java.class.path")));
        cmd.add("org.indoorar.app.Main");
        cmd.add("sample");
        cmd.add("walk");
        cmd.add("--campus");
        cmd.add(campus.toString());
        if (frames != null) {
            cmd.add("--frames");
            cmd.add(Integer.toString(frames));
        }
        if (out != null) {
            cmd.add("--out");
            cmd.add(out.toString());
        }
        return cmd;
    }

    /**
     * Runs the child to its end.
     *
     * @param progress told each output line, and the fraction done when the line says it (-1 otherwise)
     * @return the child's exit code (0 done, 2 bad input, 1 failed)
     */
    public int run(Consumer<String> progress, java.util.function.DoubleConsumer fraction)
            throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder(command()).redirectErrorStream(true);
        if (pb.environment().get("XDG_SESSION_TYPE") == null && pb.environment().get("WAYLAND_DISPLAY") == null) {
            pb.environment().put("XDG_SESSION_TYPE", "x11");
        }
        Process p = pb.start();
        process = p;
        try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
            String line;
            while ((line = r.readLine()) != null) {
                String l = line.strip();
                if (l.isEmpty()) {
                    continue;
                }
                progress.accept(l);
                Matcher m = DONE.matcher(l);
                if (m.find()) {
                    double total = Double.parseDouble(m.group(2));
                    fraction.accept(total > 0 ? Double.parseDouble(m.group(1)) / total : -1);
                }
            }
        }
        return p.waitFor();
    }

    /** Ends the child (Cancel). */
    public void cancel() {
        Process p = process;
        if (p != null) {
            p.destroy();
        }
    }
}
