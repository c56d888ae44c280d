package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.scene.Geometry;
import com.jme3.scene.Spatial;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.Origin;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * DEF/USE is shared, not copied: a USE'd Shape (or geometry with the same appearance) is one glTF
 * mesh that every use's node refers to, with the use's transform on the node. The reference for
 * what must be drawn is the same scene written out with a copy of the shape at every use.
 */
class VrmlInstancingTest {

    private static final int CHAIRS = 50;

    @TempDir
    Path dir;

    /** The chair: a seat and a back, 12 quads with a colour per face, 24 triangles. */
    private static String chair() {
        StringBuilder pts = new StringBuilder();
        StringBuilder idx = new StringBuilder();
        StringBuilder colIdx = new StringBuilder();
        double[][] boxes = {{-0.25, 0.40, -0.25, 0.25, 0.45, 0.25}, {-0.25, 0.45, -0.25, 0.25, 1.00, -0.20}};
        int[][] quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
        for (int b = 0; b < boxes.length; b++) {
            double[] x = boxes[b];
            for (int c = 0; c < 8; c++) {
                pts.append((c & 1) == 0 ? x[0] : x[3]).append(' ').append((c & 2) == 0 ? x[1] : x[4]).append(' ')
                        .append((c & 4) == 0 ? x[2] : x[5]).append(", ");
            }
            for (int[] q : quads) {
                for (int k : q) {
                    idx.append(b * 8 + k).append(' ');
                }
                idx.append("-1 ");
                colIdx.append(b).append(' ');
            }
        }
        return "Shape { appearance Appearance { material Material { diffuseColor 0.6 0.4 0.2 } }\n"
                + "  geometry IndexedFaceSet { coord Coordinate { point [ " + pts + "] }\n"
                + "    coordIndex [ " + idx + "] ccw FALSE\n"
                + "    colorPerVertex FALSE color Color { color [ 0.6 0.4 0.2, 0.2 0.4 0.6 ] } colorIndex [ " + colIdx
                + "] } }";
    }

    /** 50 seats on a 10 x 5 grid, each turned by a quarter turn more than the last, one scaled by 2. */
    private static String seats(boolean shared) {
        StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\n");
        for (int i = 0; i < CHAIRS; i++) {
            String scale = i == 7 ? " scale 2 2 2" : "";
            String use = !shared ? "DEF Chair " + chair() : i == 0 ? "DEF Chair " + chair() : "USE Chair";
            sb.append("DEF Seat_").append(i).append(" Transform { translation ").append(2 * (i % 10)).append(" 0 ")
                    .append(2 * (i / 10)).append(" rotation 0 1 0 ").append(Math.PI / 2 * (i % 4)).append(scale)
                    .append("\n  children ").append(use).append(" }\n");
        }
        return sb.toString();
    }

    private static List<?> array(GlbFile f, String key) {
        return switch (key) {
            case "meshes" -> f.gltf().meshes();
            case "nodes" -> f.gltf().nodes();
            default -> throw new IllegalArgumentException(key);
        };
    }

    @Test
    void fiftyUsesOfAChairAreOneMesh() throws IOException, VrmlException {
        Path sharedIn = dir.resolve("seats.wrl");
        Path copiedIn = dir.resolve("seats-copied.wrl");
        Files.writeString(sharedIn, seats(true));
        Files.writeString(copiedIn, seats(false));
        Path sharedOut = dir.resolve("seats.glb");
        Path copiedOut = dir.resolve("seats-copied.glb");
        ConversionReport r = VrmlToGltf.convert(sharedIn, sharedOut, ConvertOptions.defaults());
        ConversionReport rc = VrmlToGltf.convert(copiedIn, copiedOut, ConvertOptions.defaults());

        GlbFile shared = GlbFile.read(sharedOut);
        GlbFile copied = GlbFile.read(copiedOut);
        assertThat(array(shared, "meshes")).hasSize(1);
        assertThat(array(copied, "meshes")).hasSize(CHAIRS);
        // a named group per seat, and under it a node per use of the chair
        assertThat(array(shared, "nodes")).hasSize(2 * CHAIRS);
        for (org.indoorar.gltf.model.GltfNode n : shared.gltf().nodes()) {
            if ("Chair".equals(n.name())) {
                assertThat(n.mesh()).isZero();
            }
        }
        assertThat(shared.namedNodes()).hasSize(2 * CHAIRS).containsOnlyOnce("Seat_0", "Seat_49");
        assertThat(Collections.frequency(shared.namedNodes(), "Chair")).isEqualTo(CHAIRS);
        assertThat(shared.namedNodes()).isEqualTo(copied.namedNodes());

        assertThat(r.triangles()).isEqualTo(CHAIRS * 24L);
        assertThat(shared.triangleCount()).isEqualTo(CHAIRS * 24L);
        assertThat(rc.triangles()).isEqualTo(r.triangles());
        assertThat(r.shapes()).isEqualTo(CHAIRS);

        // bounds: the chair spans x, z in [-0.25, 0.25] and y in [0.4, 1]; seat 7 (at x = 14) is twice as big
        assertThat(shared.min()).containsExactly(new double[] {-0.25, 0.4, -0.5}, within(1e-5));
        assertThat(shared.max()).containsExactly(new double[] {18.25, 2.0, 8.25}, within(1e-5));
        assertThat(shared.min()).containsExactly(copied.min(), within(1e-5));
        assertThat(shared.max()).containsExactly(copied.max(), within(1e-5));

        // every triangle is drawn where the copy draws it, wound the same way, with the same material
        List<GlbGeometry.Drawn> a = GlbGeometry.read(sharedOut);
        List<GlbGeometry.Drawn> b = GlbGeometry.read(copiedOut);
        assertThat(a).hasSameSizeAs(b).hasSize(CHAIRS);
        for (int i = 0; i < a.size(); i++) {
            assertThat(a.get(i).mode()).isEqualTo(4);
            assertThat(a.get(i).xyz()).as("seat %d", i).containsExactly(b.get(i).xyz(), within(1e-5));
        }

        long sharedSize = Files.size(sharedOut);
        long copiedSize = Files.size(copiedOut);
        System.out.printf("%d chairs: shared %d mesh(es), %d bytes; copied %d meshes, %d bytes%n", CHAIRS,
                array(shared, "meshes").size(), sharedSize, array(copied, "meshes").size(), copiedSize);
        assertThat(sharedSize).isLessThan(copiedSize / 4);

        // jME draws every use, with the chair's per-face colours
        Spatial root = VrmlToGltfTest.load(sharedOut);
        List<Geometry> geoms = VrmlToGltfTest.geometries(root);
        assertThat(geoms).hasSize(CHAIRS);
        assertThat(geoms.stream().mapToInt(g -> g.getMesh().getTriangleCount()).sum()).isEqualTo(CHAIRS * 24);
        assertThat(geoms.get(0).getMesh().getBuffer(com.jme3.scene.VertexBuffer.Type.Color)).isNotNull();
    }

    @Test
    void usesUnderMirrorsAndShearStillDrawTheirOwnPlace() throws IOException, VrmlException {
        // Two plain uses share a mesh, two mirrored uses share the mirrored mesh, and a use under a
        // non-uniform scale below a rotation (a shear, which glTF nodes cannot express) gets its own copy.
        String[] transforms = {"translation 0 0 0", "translation 3 0 0 rotation 0 1 0 0.3",
            "translation 0 0 3 scale -1 1 1", "translation 3 0 3 scale 1 -2 1",
            "scale 1 3 1 children Transform { rotation 0 0 1 0.5"};
        StringBuilder shared = new StringBuilder("#VRML V2.0 utf8\n");
        StringBuilder copied = new StringBuilder("#VRML V2.0 utf8\n");
        for (int i = 0; i < transforms.length; i++) {
            String close = transforms[i].contains("children") ? " } }\n" : " }\n";
            String head = "Transform { " + transforms[i] + (transforms[i].contains("children") ? " " : "") + " children ";
            shared.append(head).append(i == 0 ? "DEF Chair " + chair() : "USE Chair").append(close);
            copied.append(head).append("DEF Chair ").append(chair()).append(close);
        }
        Path in = dir.resolve("mirrors.wrl");
        Path inCopied = dir.resolve("mirrors-copied.wrl");
        Files.writeString(in, shared);
        Files.writeString(inCopied, copied);
        Path out = dir.resolve("mirrors.glb");
        Path outCopied = dir.resolve("mirrors-copied.glb");
        VrmlToGltf.convert(in, out, ConvertOptions.defaults());
        VrmlToGltf.convert(inCopied, outCopied, ConvertOptions.defaults());
        GlbFile f = GlbFile.read(out);
        assertThat(array(f, "meshes")).hasSize(3);
        assertThat(f.triangleCount()).isEqualTo(5 * 24L);
        List<GlbGeometry.Drawn> a = GlbGeometry.read(out);
        List<GlbGeometry.Drawn> b = GlbGeometry.read(outCopied);
        assertThat(a).hasSize(5);
        for (int i = 0; i < a.size(); i++) {
            double[] xa = a.get(i).xyz();
            double[] xb = b.get(i).xyz();
            assertThat(xa).hasSameSizeAs(xb);
            // same corners in the same order: the winding (which side is the front) is kept too
            for (int t = 0; t < xa.length; t += 9) {
                double[] ta = java.util.Arrays.copyOfRange(xa, t, t + 9);
                double[] tb = java.util.Arrays.copyOfRange(xb, t, t + 9);
                assertThat(ta).as("use %d triangle %d", i, t / 9).containsExactly(tb, within(1e-5));
            }
        }
        // the mirrored uses' nodes keep a positive determinant: their mesh is the mirrored chair
        for (org.indoorar.gltf.model.GltfNode n : f.gltf().nodes()) {
            if (n.scale() != null) {
                double det = n.scale()[0] * n.scale()[1] * n.scale()[2];
                assertThat(det).as("node %s scale", n.name()).isPositive();
            }
        }
    }

    @Test
    void sharedGeometryInWorldCoordinatesKeepsMillimetres() throws IOException, VrmlException {
        Path in = dir.resolve("world-use.wrl");
        Files.writeString(in, """
                #VRML V2.0 utf8
                DEF Panel Shape { geometry IndexedFaceSet {
                  coord Coordinate { point [ 297123.456 20.0 -5039511.305, 297125.457 20.0 -5039511.305,
                                             297125.457 23.0 -5039511.305, 297123.456 23.0 -5039511.305 ] }
                  coordIndex [ 0 1 2 3 -1 ] solid FALSE } }
                Transform { translation 0.001 0 -0.002 children USE Panel }
                """);
        Path out = dir.resolve("world-use.glb");
        VrmlToGltf.convert(in, out, new ConvertOptions(null, "EPSG:32188", true));
        GlbFile f = GlbFile.read(out);
        assertThat(array(f, "meshes")).hasSize(1);
        Origin o = f.origin();
        List<GlbGeometry.Drawn> drawn = GlbGeometry.read(out);
        assertThat(drawn).hasSize(2);
        double[][] offsets = {{0, 0}, {0.001, 0.002}}; // easting, northing of the second panel
        for (int i = 0; i < 2; i++) {
            double[] xyz = drawn.get(i).xyz();
            double minE = Double.MAX_VALUE;
            double maxE = -Double.MAX_VALUE;
            for (int v = 0; v < xyz.length; v += 3) {
                double[] w = o.toWorld(xyz[v], xyz[v + 1], xyz[v + 2]);
                assertThat(w[1]).isCloseTo(5039511.305 + offsets[i][1], within(1e-4));
                minE = Math.min(minE, w[0]);
                maxE = Math.max(maxE, w[0]);
            }
            assertThat(minE).isCloseTo(297123.456 + offsets[i][0], within(1e-4));
            assertThat(maxE).isCloseTo(297125.457 + offsets[i][0], within(1e-4));
        }
    }
}
