package org.indoorar.common.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Replaces one {@code ## Heading} section of a markdown file (a benchmark's figures in
 * docs/benchmarks.md), leaving every other section as it is, or appends the section when the file
 * has none. The section runs from its heading line to the next {@code ## } heading line. Written
 * through {@link AtomicFiles}, so the file keeps its permissions and is never half written.
 */
public final class MarkdownSections {

    private MarkdownSections() {
    }

    /**
     * Writes {@code body} as the section under {@code heading} (e.g. {@code "## Scene"}).
     *
     * @param markdown the file (created with a {@code # Benchmarks} title when missing)
     * @param heading  the heading line, starting with {@code "## "}
     * @param body     the section's text below its heading
     */
    public static void replace(Path markdown, String heading, String body) throws IOException {
        if (!heading.startsWith("## ") || heading.contains("\n")) {
            throw new IllegalArgumentException("a section heading is one line starting with '## ': " + heading);
        }
        String text = Files.exists(markdown) ? Files.readString(markdown, StandardCharsets.UTF_8) : "# Benchmarks\n";
        String result = replace(text, heading, body);
        AtomicFiles.write(markdown.toAbsolutePath(), tmp -> Files.writeString(tmp, result, StandardCharsets.UTF_8));
    }

    /** The text with its {@code heading} section replaced by (or appended as) {@code body}. */
    public static String replace(String text, String heading, String body) {
        String section = heading + "\n\n" + body.strip() + "\n";
        int start = -1;
        for (int i = text.indexOf(heading); i >= 0; i = text.indexOf(heading, i + 1)) {
            boolean lineStart = i == 0 || text.charAt(i - 1) == '\n';
            int end = i + heading.length();
            boolean lineEnd = end == text.length() || text.charAt(end) == '\n' || text.charAt(end) == '\r';
            if (lineStart && lineEnd) {
                start = i;
                break;
            }
        }
        if (start < 0) {
            String sep = text.isEmpty() || text.endsWith("\n\n") ? "" : text.endsWith("\n") ? "\n" : "\n\n";
            return text + sep + section;
        }
        int next = text.indexOf("\n## ", start + heading.length());
        String rest = next < 0 ? "" : text.substring(next + 1);
        return text.substring(0, start) + section + (rest.isEmpty() ? "" : "\n" + rest);
    }
}
