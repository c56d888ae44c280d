package org.indoorar.config.library;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** Library files as text, for the tests; line numbers in the tests refer to these layouts. */
final class LibraryFixtures {
    private LibraryFixtures() {
    }

    static final String HEAD = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"                // line 1
            + "<MarkerLibrary xmlns=\"urn:indoorar:marker-library:2\" crs=\"EPSG:32188\" dictionary=\"DICT_4X4_50\">\n"; // 2

    /** A marker element of 15 lines. */
    static String marker(int id, String location, String normal, String up) {
        return "  <Marker>\n"
                + "    <MarkerId>" + id + "</MarkerId>\n"
                + "    <LinkID>room-" + id + "</LinkID>\n"
                + "    <Caption>Room " + id + "</Caption>\n"
                + "    <PatternSideDimension>200</PatternSideDimension>\n"
                + "    <AbsoluteLocationInWorld " + location + "/>\n"
                + "    <NormalVector " + normal + "/>\n"
                + "    <UpDirection " + up + "/>\n"
                + "    <DirectionVector x=\"0\" y=\"0\" z=\"1\"/>\n"
                + "    <Translation x=\"0.01\" y=\"-0.02\" z=\"0.03\"/>\n"
                + "    <Rotation x=\"0\" y=\"0\" z=\"0.001\"/>\n"
                + "    <Scale x=\"1\" y=\"1\" z=\"1\"/>\n"
                + "    <Note>fixture</Note>\n"
                + "  </Marker>\n";
    }

    static String goodMarker(int id) {
        return marker(id, "x=\"298700.412\" y=\"5039511.305\" z=\"72.689\"", "x=\"-0.836\" y=\"0.548\" z=\"0\"",
                "x=\"0\" y=\"0\" z=\"1\"");
    }

    static final String TAIL = "</MarkerLibrary>\n";

    static Path write(Path dir, String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text, StandardCharsets.UTF_8);
        return p;
    }
}
