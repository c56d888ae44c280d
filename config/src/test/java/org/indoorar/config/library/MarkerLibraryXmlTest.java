package org.indoorar.config.library;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.indoorar.config.library.LibraryFixtures.HEAD;
import static org.indoorar.config.library.LibraryFixtures.TAIL;
import static org.indoorar.config.library.LibraryFixtures.goodMarker;
import static org.indoorar.config.library.LibraryFixtures.marker;
import static org.indoorar.config.library.LibraryFixtures.write;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MarkerLibraryXmlTest {

    @TempDir
    Path dir;

    private Problem onlyProblem(Path file) {
        List<Problem> problems = MarkerLibraryXml.validate(file);
        assertThat(problems).as("problems of %s", file).hasSize(1);
        return problems.get(0);
    }

    // ------------------------------------------------------------ good files

    @Test
    void loadsEveryPropertyOfAMarker() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + goodMarker(7) + goodMarker(3) + TAIL);
        MarkerLibrary lib = MarkerLibraryXml.load(f);
        assertThat(lib.crs()).isEqualTo("EPSG:32188");
        assertThat(lib.dictionary()).isEqualTo(ArucoDictionary.DICT_4X4_50);
        assertThat(lib.size()).isEqualTo(2);
        MarkerEntry m = lib.get(0);
        assertThat(m.markerId()).isEqualTo(7);
        assertThat(m.linkId()).isEqualTo("room-7");
        assertThat(m.caption()).isEqualTo("Room 7");
        assertThat(m.sideMm()).isEqualTo(200.0);
        assertThat(m.location()).isEqualTo(new Vec3(298700.412, 5039511.305, 72.689));
        assertThat(m.normal().length()).isCloseTo(1.0, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(m.normal().x() / m.normal().y()).isCloseTo(-0.836 / 0.548, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(m.up()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(m.direction()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(m.translation()).isEqualTo(new Vec3(0.01, -0.02, 0.03));
        assertThat(m.rotation()).isEqualTo(new Vec3(0, 0, 0.001));
        assertThat(m.scale()).isEqualTo(Vec3.ONE);
        assertThat(m.note()).isEqualTo("fixture");
    }

    @Test
    void roundTripIsLossless() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + goodMarker(7) + marker(12,
                "x=\"298696.60836248304\" y=\"5039515.23124213\" z=\"73.15966358270978\"",
                "x=\"0.1\" y=\"0.2\" z=\"0.05\"", "x=\"0.3\" y=\"-0.1\" z=\"0.9\"") + TAIL);
        MarkerLibrary first = MarkerLibraryXml.load(f);
        Path g = dir.resolve("saved.xml");
        MarkerLibraryXml.save(first, g);
        MarkerLibrary second = MarkerLibraryXml.load(g);
        assertThat(second).isEqualTo(first);
        Path h = dir.resolve("saved-again.xml");
        MarkerLibraryXml.save(second, h);
        assertThat(Files.readString(h)).isEqualTo(Files.readString(g));
    }

    @Test
    void optionalAdjustmentsDefault() throws Exception {
        String m = "  <Marker><MarkerId>1</MarkerId><LinkID>a</LinkID><Caption/>"
                + "<PatternSideDimension>150</PatternSideDimension>"
                + "<AbsoluteLocationInWorld x=\"1\" y=\"2\" z=\"3\"/><NormalVector x=\"1\" y=\"0\" z=\"0\"/>"
                + "<UpDirection x=\"0\" y=\"0\" z=\"1\"/><DirectionVector x=\"0\" y=\"0\" z=\"1\"/></Marker>\n";
        MarkerLibrary lib = MarkerLibraryXml.load(write(dir, "lib.xml", HEAD + m + TAIL));
        MarkerEntry e = lib.get(0);
        assertThat(e.caption()).isEmpty();
        assertThat(e.translation()).isEqualTo(Vec3.ZERO);
        assertThat(e.rotation()).isEqualTo(Vec3.ZERO);
        assertThat(e.scale()).isEqualTo(Vec3.ONE);
        assertThat(e.note()).isNull();
    }

    @Test
    void upIsMadeOrthogonalToTheNormalOnLoad() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + marker(2, "x=\"0\" y=\"0\" z=\"0\"", "x=\"0\" y=\"-1\" z=\"0\"",
                "x=\"0\" y=\"0.3\" z=\"1\"") + TAIL);
        MarkerEntry e = MarkerLibraryXml.load(f).get(0);
        assertThat(e.up().dot(e.normal())).isCloseTo(0, org.assertj.core.data.Offset.offset(1e-15));
        assertThat(e.up().x()).isEqualTo(0);
        assertThat(e.up().y()).isCloseTo(0, org.assertj.core.data.Offset.offset(1e-15));
        assertThat(e.up().z()).isCloseTo(1, org.assertj.core.data.Offset.offset(1e-15));
    }

    @Test
    void saveReplacesAtomicallyAndLeavesNoTemporaryFile() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + goodMarker(1) + TAIL);
        MarkerLibrary lib = MarkerLibraryXml.load(f);
        MarkerLibraryXml.save(lib.withMarker(lib.get(0).withMarkerId(2)), f);
        assertThat(MarkerLibraryXml.load(f).size()).isEqualTo(2);
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactly("lib.xml");
        }
    }

    @Test
    void saveGivesOrdinaryPermissionsAndKeepsThoseOfTheFileItReplaces() throws Exception {
        org.junit.jupiter.api.Assumptions.assumeTrue(
                Files.getFileStore(dir).supportsFileAttributeView(java.nio.file.attribute.PosixFileAttributeView.class));
        Path f = write(dir, "lib.xml", HEAD + goodMarker(1) + TAIL);
        MarkerLibrary lib = MarkerLibraryXml.load(f);
        Path fresh = dir.resolve("fresh.xml");
        MarkerLibraryXml.save(lib, fresh);
        assertThat(java.nio.file.attribute.PosixFilePermissions.toString(Files.getPosixFilePermissions(fresh)))
                .isEqualTo("rw-r--r--");
        Files.setPosixFilePermissions(f, java.nio.file.attribute.PosixFilePermissions.fromString("rw-rw-r--"));
        MarkerLibraryXml.save(lib, f);
        assertThat(java.nio.file.attribute.PosixFilePermissions.toString(Files.getPosixFilePermissions(f)))
                .isEqualTo("rw-rw-r--");
    }

    @Test
    void aFailedSaveKeepsTheGoodFile() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + goodMarker(1) + TAIL);
        String before = Files.readString(f);
        // A caption with a character XML 1.0 cannot hold makes the marshaller fail mid-way.
        MarkerEntry bad = new MarkerEntry(5, "x", "bell\u0007", 100, Vec3.ZERO, Vec3.UNIT_X, Vec3.UNIT_Z,
                Vec3.UNIT_Z, null, null, null, null);
        MarkerLibrary lib = MarkerLibraryXml.load(f).withMarker(bad);
        assertThatThrownBy(() -> MarkerLibraryXml.save(lib, f)).isInstanceOf(IOException.class);
        assertThat(Files.readString(f)).isEqualTo(before);
        try (var files = Files.list(dir)) {
            assertThat(files.count()).isEqualTo(1);
        }
    }

    // ------------------------------------------------------------ missing files

    @Test
    void nullOrBlankFileName() {
        assertThatThrownBy(() -> MarkerLibraryXml.load(null)).isInstanceOf(MarkerLibraryException.class)
                .hasMessageContaining("no file name given");
        assertThatThrownBy(() -> MarkerLibraryXml.load(Path.of(" "))).isInstanceOf(MarkerLibraryException.class)
                .hasMessageContaining("no file name given");
    }

    @Test
    void missingFile() {
        Path f = dir.resolve("nope.xml");
        assertThatThrownBy(() -> MarkerLibraryXml.load(f)).isInstanceOf(MarkerLibraryException.class)
                .hasMessage(f + ": no such file");
    }

    @Test
    void directoryInsteadOfFile() {
        assertThatThrownBy(() -> MarkerLibraryXml.load(dir)).isInstanceOf(MarkerLibraryException.class)
                .hasMessageContaining("is a directory");
    }

    @Test
    void emptyFile() throws Exception {
        Problem p = onlyProblem(write(dir, "empty.xml", ""));
        assertThat(p.line()).isEqualTo(1);
        assertThat(p.message()).contains("the file is empty");
    }

    // ------------------------------------------------------------ hostile files

    @Test
    void aDoctypeIsRefusedWhereItStarts() throws Exception {
        String entity = "<?xml version=\"1.0\"?>\n<!-- a comment -->\n  <!DOCTYPE MarkerLibrary [ <!ENTITY x SYSTEM "
                + "\"file:///etc/passwd\"> ]>\n" + HEAD.substring(HEAD.indexOf('\n') + 1) + goodMarker(1)
                        .replace("Room 1", "&x;") + TAIL;
        Problem p = onlyProblem(write(dir, "xxe.xml", entity));
        assertThat(p.line()).isEqualTo(3);
        assertThat(p.column()).isEqualTo(3);
        assertThat(p.message()).startsWith("a DOCTYPE is not allowed in a marker library");
        // without an internal subset, and with a byte order mark before it
        Path plain = write(dir, "dtd.xml", "\uFEFF<!DOCTYPE MarkerLibrary SYSTEM \"lib.dtd\">\n" + HEAD.substring(HEAD.indexOf('\n') + 1)
                + goodMarker(1) + TAIL);
        assertThatThrownBy(() -> MarkerLibraryXml.load(plain)).isInstanceOf(MarkerLibraryException.class)
                .hasMessage(plain + ":1:1: " + LibraryBytes.NO_DOCTYPE);
        // a byte order mark and another declared encoding (found by fuzzing: the JDK's DTD scanner
        // then failed with a MissingResourceException)
        Path latin = dir.resolve("latin.xml");
        Files.write(latin, ("\uFEFF<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<!DOCTYPE x PUBLIC \"\" \"http://foo\"[>"
                + "erLi\u00b2y xmln\u0000\u0000r:DICT>\n").getBytes(java.nio.charset.StandardCharsets.UTF_8));
        assertThatThrownBy(() -> MarkerLibraryXml.load(latin)).isInstanceOf(MarkerLibraryException.class)
                .hasMessage(latin + ":2:1: " + LibraryBytes.NO_DOCTYPE);
    }

    @Test
    void anUnknownDeclaredEncodingIsNamed() throws Exception {
        Problem p = onlyProblem(write(dir, "enc.xml", "<?xml version=\"1.0\" encoding=\"KLINGON-8\"?>\n<MarkerLibrary/>\n"));
        assertThat(p.message()).contains("the encoding 'KLINGON-8', which is not known");
    }

    @Test
    void anEndlessInputIsRefusedAtTheLimit() {
        Path zero = Path.of("/dev/zero");
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.exists(zero));
        assertThatThrownBy(() -> MarkerLibraryXml.load(zero)).isInstanceOf(MarkerLibraryException.class)
                .hasMessage("/dev/zero: holds more than 4 MiB (4,194,304 bytes), the most a marker library may be: "
                        + "is it the right file?");
    }

    @Test
    void aFileOverTheLimitIsRefusedBeforeItIsRead() throws Exception {
        Path big = dir.resolve("big.xml");
        try (var out = Files.newOutputStream(big)) {
            out.write(HEAD.getBytes(java.nio.charset.StandardCharsets.UTF_8));
            byte[] note = ("<!--" + "x".repeat(1 << 16) + "-->\n").getBytes(java.nio.charset.StandardCharsets.UTF_8);
            for (int i = 0; i < 70; i++) {
                out.write(note);
            }
            out.write(TAIL.getBytes(java.nio.charset.StandardCharsets.UTF_8));
        }
        Problem p = onlyProblem(big);
        assertThat(p.message()).startsWith("is 4.4 MiB (").endsWith("a marker library may be at most 4 MiB: is it the right file?");
    }

    @Test
    void aNamedPipeIsReadOnce() throws Exception {
        Path fifo = dir.resolve("pipe.xml");
        Process mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
        org.junit.jupiter.api.Assumptions.assumeTrue(mk.waitFor() == 0, "no mkfifo");
        Path good = write(dir, "good.xml", HEAD + goodMarker(4) + TAIL);
        Process cat = new ProcessBuilder("sh", "-c", "cat '" + good + "' > '" + fifo + "'").start();
        try {
            assertThat(MarkerLibraryXml.load(fifo).get(0).markerId()).isEqualTo(4);
        } finally {
            cat.destroyForcibly().waitFor();
        }
    }

    @Test
    void devNullIsAnEmptyFile() {
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.exists(Path.of("/dev/null")));
        assertThat(onlyProblem(Path.of("/dev/null")).message()).contains("the file is empty");
    }

    // ------------------------------------------------------------ bad XML and schema

    @Test
    void notXml() throws Exception {
        Problem p = onlyProblem(write(dir, "bad.xml", "<?xml version=\"1.0\"?>\n<MarkerLibrary>\n  <Marker>\n</MarkerLibrary>\n"));
        assertThat(p.line()).isEqualTo(2);
        assertThat(p.message()).contains("the root element must be MarkerLibrary in namespace");
        Problem q = onlyProblem(write(dir, "text.xml", "this is not xml\n"));
        assertThat(q.line()).isEqualTo(1);
        assertThat(q.message()).startsWith("not well-formed XML");
        Problem r = onlyProblem(write(dir, "broken.xml", HEAD + "  <Marker>\n    <MarkerId>1</MarkerID>\n" + TAIL));
        assertThat(r.line()).isEqualTo(4);
        assertThat(r.message()).containsIgnoringCase("MarkerId");
    }

    @Test
    void wrongRootOrNamespace() throws Exception {
        Problem p = onlyProblem(write(dir, "root.xml", "<?xml version=\"1.0\"?>\n\n<Markers xmlns=\"urn:indoorar:marker-library:2\"/>\n"));
        assertThat(p.line()).isEqualTo(3);
        assertThat(p.message()).contains("found {urn:indoorar:marker-library:2}Markers");
        Problem q = onlyProblem(write(dir, "ns.xml", "<MarkerLibrary xmlns=\"urn:other\"/>\n"));
        assertThat(q.message()).contains("found {urn:other}MarkerLibrary");
        Problem legacy = onlyProblem(write(dir, "legacy.xml", "<MarkerLibrary/>\n"));
        assertThat(legacy.message()).contains("found MarkerLibrary without a namespace").contains("import-legacy");
    }

    @Test
    void bytesThatAreNotUtf8AreRefusedWithTheirPlaceAndNothingOnStderr() throws Exception {
        Path latin = dir.resolve("latin.xml");
        Files.write(latin, "<?xml version=\"1.0\"?>\n<MarkerLibrary>caf\u00e9</MarkerLibrary>\n"
                .getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        java.io.PrintStream err = System.err;
        java.io.ByteArrayOutputStream captured = new java.io.ByteArrayOutputStream();
        Problem p;
        try {
            System.setErr(new java.io.PrintStream(captured, true, java.nio.charset.StandardCharsets.UTF_8));
            p = onlyProblem(latin);
        } finally {
            System.setErr(err);
        }
        assertThat(captured.toString(java.nio.charset.StandardCharsets.UTF_8)).doesNotContain("[Fatal Error]");
        assertThat(p.line()).isEqualTo(2);
        assertThat(p.column()).isEqualTo(19);
        assertThat(p.message()).contains("not UTF-8").contains("0xE9");
        // a declared other encoding is the parser's to decode
        Path declared = dir.resolve("declared.xml");
        Files.write(declared, "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<MarkerLibrary>caf\u00e9</MarkerLibrary>\n"
                .getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        assertThat(onlyProblem(declared).message()).doesNotContain("not UTF-8").contains("without a namespace");
        // a byte that is not of the declared encoding is placed too, and nothing is printed on stderr
        Path ascii = dir.resolve("ascii.xml");
        Files.write(ascii, "<?xml version=\"1.0\" encoding=\"US-ASCII\"?>\n<MarkerLibrary><!-- caf\u00e9 --></MarkerLibrary>\n"
                .getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        try {
            captured.reset();
            System.setErr(new java.io.PrintStream(captured, true, java.nio.charset.StandardCharsets.UTF_8));
            p = onlyProblem(ascii);
        } finally {
            System.setErr(err);
        }
        assertThat(captured.toString(java.nio.charset.StandardCharsets.UTF_8)).isEmpty();
        assertThat(p.toString()).isEqualTo(ascii + ":2:24: not US-ASCII text: byte 0xE9 at offset 65 "
                + "(the encoding the XML declaration names)");
    }

    @Test
    void missingElement() throws Exception {
        String m = goodMarker(4).replace("    <Caption>Room 4</Caption>\n", "");
        Problem p = onlyProblem(write(dir, "lib.xml", HEAD + m + TAIL));
        assertThat(p.line()).isEqualTo(6);   // PatternSideDimension came where Caption was expected
        assertThat(p.marker()).isEqualTo("marker #1 (id 4)");
        assertThat(p.message()).contains("PatternSideDimension").contains("Caption");
    }

    @Test
    void nonNumericCoordinate() throws Exception {
        String m = goodMarker(4).replace("y=\"5039511.305\"", "y=\"5039511,305\"");
        Problem p = onlyProblem(write(dir, "lib.xml", HEAD + goodMarker(1) + m + TAIL));
        assertThat(p.line()).isEqualTo(2 + 14 + 6);
        assertThat(p.marker()).isEqualTo("marker #2 (id 4)");
        assertThat(p.message()).contains("5039511,305").contains("double");
        assertThat(p.toString()).startsWith(dir.resolve("lib.xml") + ":22:");
    }

    @Test
    void nanCoordinate() throws Exception {
        String m = goodMarker(4).replace("z=\"72.689\"", "z=\"NaN\"");
        Problem p = onlyProblem(write(dir, "lib.xml", HEAD + m + TAIL));
        assertThat(p.line()).isEqualTo(8);
        assertThat(p.message()).isEqualTo("AbsoluteLocationInWorld z is NaN; coordinates must be finite numbers");
    }

    @Test
    void zeroNormal() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + marker(3, "x=\"0\" y=\"0\" z=\"0\"", "x=\"0\" y=\"0\" z=\"0\"",
                "x=\"0\" y=\"0\" z=\"1\"") + TAIL);
        Problem p = onlyProblem(f);
        assertThat(p.line()).isEqualTo(9);
        assertThat(p.marker()).isEqualTo("marker #1 (id 3)");
        assertThat(p.message()).startsWith("NormalVector is zero");
    }

    @Test
    void upParallelToNormal() throws Exception {
        Path f = write(dir, "lib.xml", HEAD + marker(3, "x=\"0\" y=\"0\" z=\"0\"", "x=\"0\" y=\"0\" z=\"1\"",
                "x=\"0.05\" y=\"0\" z=\"-1\"") + TAIL);
        Problem p = onlyProblem(f);
        assertThat(p.line()).isEqualTo(10);
        assertThat(p.message()).startsWith("UpDirection is 2.9 degrees from the NormalVector's line");
    }

    @Test
    void duplicateIds() throws Exception {
        Problem p = onlyProblem(write(dir, "lib.xml", HEAD + goodMarker(5) + goodMarker(5) + TAIL));
        assertThat(p.line()).isEqualTo(2 + 14 + 1);
        assertThat(p.marker()).isEqualTo("marker #2 (id 5)");
        assertThat(p.message()).isEqualTo("MarkerId 5 is already used by marker #1 (id 5)");
    }

    @Test
    void unknownDictionary() throws Exception {
        Problem p = onlyProblem(write(dir, "lib.xml", HEAD.replace("DICT_4X4_50", "DICT_9X9_50") + goodMarker(1) + TAIL));
        assertThat(p.line()).isEqualTo(2);
        assertThat(p.message()).startsWith("unknown dictionary 'DICT_9X9_50'");
    }

    @Test
    void idOutsideTheDictionary() throws Exception {
        Problem p = onlyProblem(write(dir, "lib.xml", HEAD + goodMarker(50) + TAIL));
        assertThat(p.line()).isEqualTo(3);
        assertThat(p.message()).isEqualTo("MarkerId 50 is not in DICT_4X4_50, whose ids are 0 to 49");
    }

    @Test
    void everyProblemIsReportedAtOnce() throws Exception {
        String bad1 = marker(3, "x=\"0\" y=\"0\" z=\"0\"", "x=\"0\" y=\"0\" z=\"0\"", "x=\"0\" y=\"0\" z=\"1\"");
        Path f = write(dir, "lib.xml", HEAD + bad1 + goodMarker(60) + goodMarker(3) + TAIL);
        assertThat(MarkerLibraryXml.validate(f)).extracting(Problem::line).containsExactly(9, 17, 31);
    }

    // ------------------------------------------------------------ the library API

    @Test
    void outOfRangeIndexFailsCleanly() throws Exception {
        MarkerLibrary lib = MarkerLibraryXml.load(write(dir, "lib.xml", HEAD + goodMarker(1) + TAIL));
        assertThatThrownBy(() -> lib.get(1)).isInstanceOf(IndexOutOfBoundsException.class)
                .hasMessage("marker index 1 is out of range: the library has 1 marker");
        assertThatThrownBy(() -> lib.get(-1)).isInstanceOf(IndexOutOfBoundsException.class);
    }
}
