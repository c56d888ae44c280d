package org.indoorar.config.library.legacy;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import org.indoorar.common.testing.RealData;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryException;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.config.library.Problem;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class LegacyImporterTest {

    @TempDir
    Path dir;

    /** The thesis's own Appendix A example, as printed. */
    @Test
    void importsAppendixAAsPrinted() throws Exception {
        Path appendix = RealData.shared("thesis/appendix-a-marker-library-as-printed.xml");
        LegacyImporter.Result r = LegacyImporter.withDefaults().importFile(appendix);
        MarkerLibrary lib = r.library();
        assertThat(lib.size()).isEqualTo(3);
        MarkerEntry first = lib.get(0);
        assertThat(first.markerId()).isZero();
        assertThat(first.linkId()).isEqualTo("5125");
        assertThat(first.sideMm()).isEqualTo(115.0);
        assertThat(first.location().x()).isCloseTo(298700.412, offset(1e-9));
        assertThat(first.location().y()).isCloseTo(5039511.305, offset(1e-9));
        assertThat(first.location().z()).isCloseTo(72.689, offset(1e-9));
        assertThat(first.normal().x()).isCloseTo(-0.836, offset(0.001));
        assertThat(first.normal().y()).isCloseTo(0.548, offset(0.001));
        assertThat(first.normal().z()).isCloseTo(0.0, offset(1e-12));
        assertThat(first.up()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(first.note()).contains("4x4_384_47.patt");
        assertThat(lib.get(1).linkId()).isEqualTo("ElevatorCorner");
        assertThat(lib.get(1).location().y()).isCloseTo(5039515.23124213, offset(1e-8));
        assertThat(lib.get(2).markerId()).isEqualTo(2);
        // Each marker's Scale 0,0,0 becomes 1 with a warning naming the line.
        assertThat(r.warnings()).hasSize(3).allSatisfy(w -> assertThat(w.message()).contains("Scale 0, 0, 0"));
        assertThat(lib.markers()).allSatisfy(m -> assertThat(m.scale()).isEqualTo(Vec3.ONE));

        // And the result is a valid format-2 library.
        Path out = dir.resolve("imported.xml");
        MarkerLibraryXml.save(lib, out);
        assertThat(MarkerLibraryXml.load(out)).isEqualTo(lib);
    }

    @Test
    void readsTheThesisXsdFormWithAttributes() throws Exception {
        Path f = dir.resolve("xsd-form.xml");
        Files.writeString(f, """
                <?xml version="1.0" encoding="utf-8"?>
                <MarkerLibrary>
                  <Marker>
                    <PatternFileName>patterns/room_12.patt</PatternFileName>
                    <LinkID>R12</LinkID>
                    <Caption>Room 12</Caption>
                    <PatternSideDimension>80</PatternSideDimension>
                    <AbbsoluteLocationInWorld x="298650.5" y="71.25" z="-5039490.75"/>
                    <NormalVector x="0" y="0" z="1"/>
                    <UpDirection x="0" y="1" z="0"/>
                    <DirectionVector x="0" y="1" z="0"/>
                    <Translation x="0.1" y="0.2" z="0.3"/>
                    <Rotation x="0" y="0.5" z="0"/>
                    <Scale x="0.5" y="0.25" z="1"/>
                  </Marker>
                </MarkerLibrary>
                """);
        LegacyImporter imp = new LegacyImporter(ArucoDictionary.DICT_5X5_1000, "EPSG:32188", Map.of("room_12.patt", 245));
        LegacyImporter.Result r = imp.importFile(f);
        MarkerEntry m = r.library().get(0);
        assertThat(r.warnings()).isEmpty();
        assertThat(m.markerId()).isEqualTo(245);
        assertThat(m.caption()).isEqualTo("Room 12");
        assertThat(m.location()).isEqualTo(new Vec3(298650.5, 5039490.75, 71.25));
        // Java3D +z is south: the normal (0,0,1) faces south, -N in world.
        assertThat(m.normal()).isEqualTo(new Vec3(0, -1, 0));
        assertThat(m.up()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(m.translation()).isEqualTo(new Vec3(0.1, -0.3, 0.2));
        assertThat(m.rotation()).isEqualTo(new Vec3(0, -0.0, 0.5));
        assertThat(m.scale()).isEqualTo(new Vec3(0.5, 1, 0.25));
    }

    @Test
    void numbersPatternsInOrderSkippingNothing() throws Exception {
        Path f = dir.resolve("two.xml");
        String marker = """
                <Marker><PatternFileName>%s</PatternFileName><LinkID>L</>
                <PatternSideDimension> 100 </>
                <AbosoluteLocationInWorld><x>1</x><y>2</y><z>-3</z></AbosoluteLocationInWorld>
                <NormalVector><x>1</x><y>0</y><z>0</z></NormalVector>
                <UpDirection><x>0</x><y>1</y><z>0</z></UpDirection></Marker>
                """;
        Files.writeString(f, "<MarkerLibrary>" + marker.formatted("a.patt") + marker.formatted("b.patt") + "</MarkerLibrary>");
        MarkerLibrary lib = LegacyImporter.withDefaults().importFile(f).library();
        assertThat(lib.markers()).extracting(MarkerEntry::markerId).containsExactly(0, 1);
        assertThat(lib.get(1).location()).isEqualTo(new Vec3(1, 3, 2));
    }

    @Test
    void badNumberNamesLineAndMarker() throws Exception {
        Path f = dir.resolve("bad.xml");
        Files.writeString(f, """
                <MarkerLibrary>
                  <Marker>
                    <PatternFileName>a.patt</PatternFileName>
                    <LinkID>L</>
                    <PatternSideDimension> 100 </>
                    <AbosoluteLocationInWorld>
                      <x> 298700.412</x>
                      <y> 72,689</y>
                      <z> -5039511.305</z>
                    </AbosoluteLocationInWorld>
                    <NormalVector><x>1</x><y>0</y><z>0</z></NormalVector>
                    <UpDirection><x>0</x><y>1</y><z>0</z></UpDirection>
                  </Marker>
                </MarkerLibrary>
                """);
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .satisfies(e -> {
                    List<Problem> ps = ((MarkerLibraryException) e).problems();
                    assertThat(ps).hasSize(1);
                    assertThat(ps.get(0).line()).isEqualTo(8);
                    assertThat(ps.get(0).marker()).isEqualTo("marker #1 (id 0)");
                    assertThat(ps.get(0).message()).isEqualTo("AbosoluteLocationInWorld y '72,689' is not a number");
                });
    }

    @Test
    void mismatchedEndTagIsASyntaxErrorWithItsLine() throws Exception {
        Path f = dir.resolve("bad.xml");
        Files.writeString(f, "<MarkerLibrary>\n  <Marker>\n    <LinkID>L</Caption>\n  </Marker>\n</MarkerLibrary>\n");
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessage(f + ":3:14: end tag </Caption> does not match <LinkID> opened at line 3");
    }

    @Test
    void missingElementsAreAllReported() throws Exception {
        Path f = dir.resolve("bad.xml");
        Files.writeString(f, "<MarkerLibrary>\n  <Marker>\n    <PatternFileName>a</>\n  </Marker>\n</MarkerLibrary>\n");
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .satisfies(e -> assertThat(((MarkerLibraryException) e).problems()).extracting(Problem::message)
                        .containsExactly("LinkID is missing", "PatternSideDimension is missing",
                                "AbsoluteLocationInWorld is missing", "NormalVector is missing", "UpDirection is missing"));
    }

    @Test
    void idMapFileAndPatternsMissingFromIt() throws Exception {
        Path map = dir.resolve("ids.txt");
        Files.writeString(map, "# pattern = id\n4x4_384_47.patt = 7\nC:/x/other.patt=9\nbroken line\n");
        assertThatThrownBy(() -> LegacyImporter.readIdMap(map)).isInstanceOf(MarkerLibraryException.class)
                .hasMessage(map + ":4:1: expected 'pattern = id', got 'broken line'");
        Files.writeString(map, "# pattern = id\n4x4_384_47.patt = 7\nC:/x/other.patt=9\n");
        assertThat(LegacyImporter.readIdMap(map)).containsExactlyInAnyOrderEntriesOf(
                Map.of("4x4_384_47.patt", 7, "C:/x/other.patt", 9));
    }

    // ------------------------------------------------------------ hostile files

    private static final String ONE_MARKER = """
            <MarkerLibrary>
              <Marker><PatternFileName>a.patt</PatternFileName><LinkID>&x;</>
                <PatternSideDimension> 100 </>
                <AbosoluteLocationInWorld><x>1</x><y>2</y><z>-3</z></AbosoluteLocationInWorld>
                <NormalVector><x>1</x><y>0</y><z>0</z></NormalVector>
                <UpDirection><x>0</x><y>1</y><z>0</z></UpDirection></Marker>
            </MarkerLibrary>
            """;

    @Test
    void aDoctypeIsRefusedWithItsLineAndColumn() throws Exception {
        Path f = dir.resolve("xxe.xml");
        Files.writeString(f, "<?xml version=\"1.0\"?>\n  <!DOCTYPE MarkerLibrary SYSTEM \"markers.dtd\">\n" + ONE_MARKER);
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessage(f + ":2:3: " + LooseXml.NO_DOCTYPE);
        Files.writeString(f, "<!DOCTYPE MarkerLibrary [\n <!ENTITY x SYSTEM \"file:///etc/passwd\">\n]>\n" + ONE_MARKER);
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessage(f + ":1:1: " + LooseXml.NO_DOCTYPE);
        // a declaration on its own, without a DOCTYPE
        Files.writeString(f, "<MarkerLibrary>\n  <!ENTITY x \"y\">\n</MarkerLibrary>\n");
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessageStartingWith(f + ":2:3: a markup declaration (<!ENTITY) is not allowed");
    }

    @Test
    void anEndlessInputIsRefusedAtTheLimit() {
        Path zero = Path.of("/dev/zero");
        org.junit.jupiter.api.Assumptions.assumeTrue(Files.exists(zero));
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(zero))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessage("/dev/zero: holds more than 4 MiB (4,194,304 bytes), the most a marker file may be: "
                        + "is it the right file?");
        assertThatThrownBy(() -> LegacyImporter.readIdMap(zero))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessage("/dev/zero: holds more than 1 MiB (1,048,576 bytes), the most an id map may be: "
                        + "is it the right file?");
        assertThat((System.nanoTime() - t0) / 1e9).isLessThan(10);
    }

    @Test
    void bytesThatAreNotUtf8AreRefusedWithTheirPlace() throws Exception {
        Path f = dir.resolve("latin.xml");
        Files.write(f, "<MarkerLibrary>\n  <Marker><Caption>caf\u00e9</Caption>".getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        assertThatThrownBy(() -> LegacyImporter.withDefaults().importFile(f))
                .isInstanceOf(MarkerLibraryException.class)
                .hasMessage(f + ":2:23: not UTF-8 text: byte 0xE9 at offset 38");
    }
}
