package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.bounding.BoundingBox;
import com.jme3.font.BitmapText;
import com.jme3.math.Vector3f;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GlbFile;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.LoadedModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** VRML Text: kept as text in the glTF node extras, drawn by IndoorAR's reader where VRML puts it. */
class VrmlTextTest {

    @TempDir
    Path dir;

    private static final String ROOM_LABEL = """
            #VRML V2.0 utf8
            DEF Label_H819 Transform { translation 2 2.5 -3 rotation 0 1 0 1.5707963 children Shape {
              appearance Appearance { material Material { diffuseColor 0 0 1 } }
              geometry Text { string ["H-819" "Lab"] fontStyle FontStyle { size 0.3 spacing 1.5 justify "MIDDLE" } } } }
            """;

    @Test
    void textIsKeptWithItsFontStyleAndColour() throws Exception {
        Path wrl = dir.resolve("label.wrl");
        Files.writeString(wrl, ROOM_LABEL);
        Path glb = dir.resolve("label.glb");
        ConversionReport r = VrmlToGltf.convert(wrl, glb, ConvertOptions.defaults());
        assertThat(r.texts()).isEqualTo(1);
        assertThat(r.warnings()).noneMatch(w -> w.message().contains("Text"));
        GlbFile g = GlbFile.read(glb);
        assertThat(g.namedNodes()).contains("Label_H819");
        Map<?, ?> text = g.gltf().nodes().stream().map(n -> n.extras()).filter(e -> e.containsKey(VrmlToGltf.TEXT_EXTRA)).map(e -> (Map<?, ?>) e.get(VrmlToGltf.TEXT_EXTRA))
                .findFirst().orElseThrow();
        assertThat(text.get("lines")).isEqualTo(List.of("H-819", "Lab"));
        assertThat(((Number) text.get("size")).doubleValue()).isEqualTo(0.3);
        assertThat(((Number) text.get("spacing")).doubleValue()).isEqualTo(1.5);
        assertThat(text.get("justify")).isEqualTo("MIDDLE");
        assertThat(text.get("color")).isEqualTo(List.of(0.0, 0.0, 1.0, 1.0));
    }

    @Test
    void theReaderDrawsEachLineOnItsBaselineCentredOnTheTextsOrigin() throws Exception {
        Path wrl = dir.resolve("label.wrl");
        Files.writeString(wrl, ROOM_LABEL);
        Path glb = dir.resolve("label.glb");
        VrmlToGltf.convert(wrl, glb, ConvertOptions.defaults());
        DesktopAssetManager assets = new DesktopAssetManager(true);
        LoadedModel m = new GlbLoader(assets).load(glb);
        assertThat(m.elementIds()).contains("Label_H819");
        m.spatial().updateGeometricState();
        List<BitmapText> lines = new ArrayList<>();
        m.spatial().depthFirstTraversal(s -> {
            if (s instanceof BitmapText t) {
                lines.add(t);
            }
        });
        assertThat(lines).extracting(BitmapText::getText).containsExactly("H-819", "Lab");
        assertThat(ElementIds.of(lines.get(0))).isEqualTo("Label_H819");
        // Turned 90 degrees about +y, the text's x axis runs along -z (world south) and it faces +x.
        for (int i = 0; i < 2; i++) {
            BoundingBox b = (BoundingBox) lines.get(i).getWorldBound();
            assertThat(b.getCenter().z).as("line %d centred on the origin", i).isCloseTo(-3f, within(0.01f));
            assertThat(b.getCenter().x).isCloseTo(2f, within(1e-3f));
            assertThat(b.getZExtent()).isGreaterThan(0.1f);
        }
        // Baselines 0.3 x 1.5 = 0.45 m apart: the second line's box is 0.45 m lower.
        float dy = lines.get(0).getWorldBound().getCenter().y - lines.get(1).getWorldBound().getCenter().y;
        assertThat(dy).isCloseTo(0.45f, within(0.06f));
        // The first line stands on y = 2.5: "H-819" has no descender, its capitals about 3/4 of the size high.
        BoundingBox first = (BoundingBox) lines.get(0).getWorldBound();
        assertThat(first.getCenter().y - first.getYExtent()).isCloseTo(2.5f, within(0.3f / 21)); // one font pixel
        assertThat(2 * first.getYExtent()).isBetween(0.6f * 0.3f, 0.85f * 0.3f);
    }
}
