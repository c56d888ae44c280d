package org.indoorar.scene.aug;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BuildingNamesTest {

    @TempDir
    Path dir;

    private final DesktopAssetManager assets = new DesktopAssetManager(true);

    /** A box-ish building: a roof quad at height {@code h} over [x0, x0 + 20] x [-10, 10] (glTF axes). */
    private static Primitive roof(float x0, float h, int mat) {
        float[] p = {x0, 0, 10, x0 + 20, 0, 10, x0 + 20, h, -10, x0, h, -10};
        float[] n = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
        return Primitive.triangles(p, n, new int[] {0, 1, 2, 0, 2, 3}, mat);
    }

    @Test
    void aCaptionFloatsAboveEveryNamedBuildingAndSurvivesAHiddenModel() throws IOException {
        Origin o = new Origin(297_000, 5_040_000, 30, "EPSG:32188");
        GltfBuilder b = new GltfBuilder().origin(o);
        int m = b.addMaterial(Material.opaque("facade", 0.8f, 0.8f, 0.8f));
        b.addNode(new org.indoorar.gltf.Node("H", List.of(), null, null, null, b.addMesh(Mesh.of("H", roof(0, 50, m))),
                -1, java.util.Map.of("id", "H", "name", "Henry F. Hall Building", "height", 50.0)));
        b.addNode(new org.indoorar.gltf.Node("EV", List.of(), null, null, null, b.addMesh(Mesh.of("EV", roof(40, 70, m))),
                -1, java.util.Map.of("id", "EV", "name", "Engineering and Visual Arts", "height", 70.0)));
        // a block without a name gets no caption
        b.addNode(org.indoorar.gltf.Node.ofMesh("Lot-3", b.addMesh(Mesh.of("Lot-3", roof(80, 0.1f, m)))));
        Path f = dir.resolve("campus.glb");
        b.write(f);

        JmeSiteFrame site = new JmeSiteFrame(297_000, 5_040_000, 0);
        SceneGraph scene = new SceneGraph(site, assets);
        scene.load(new GlbLoader(assets), f);
        Camera cam = new Camera(800, 600);
        cam.setFrustumPerspective(50, 800 / 600f, 1, 5000);
        cam.setLocation(site.worldToJme(new Vec3(296_900, 5_039_900, 100)));
        cam.lookAt(site.worldToJme(new Vec3(297_030, 5_040_000, 60)), Vector3f.UNIT_Y);

        BuildingNames names = new BuildingNames(scene, assets, cam, 3f, CaptionControl.thesisMinimumPixels(600));
        assertThat(names.shown()).isFalse();
        names.setShown(true);
        assertThat(names.node().getParent()).isSameAs(scene.augmentation());
        List<Spatial> captions = names.node().getChildren();
        // each building's full name, and its id as the short form where the full name does not fit
        assertThat(captions).extracting(Spatial::getName).containsExactly("building-name:Henry F. Hall Building",
                "building-name:H", "building-name:Engineering and Visual Arts", "building-name:EV");
        Spatial hall = captions.get(0);
        assertThat(ElementIds.own(hall)).isEqualTo("H");
        // above the roof's centre: world E 297,010, N 5,040,000, H 30 + 50 + 3
        Vec3 at = site.jmeToWorld(hall.getWorldTranslation());
        assertThat(at.x()).isCloseTo(297_010, within(1e-3));
        assertThat(at.y()).isCloseTo(5_040_000, within(1e-3));
        assertThat(at.z()).isCloseTo(83, within(1e-3));

        scene.setModelVisible(false);
        assertThat(scene.augmentation().getCullHint()).isNotEqualTo(Spatial.CullHint.Always);
        assertThat(names.node().getParent()).isSameAs(scene.augmentation());

        names.setShown(false);
        assertThat(names.node().getParent()).isNull();
        assertThat(scene.augmentation().getChildren()).doesNotContain(names.node());
        names.setShown(true);
        assertThat(names.refresh()).isEqualTo(2);
    }

    @Test
    void refreshPicksUpModelsAddedLater() throws IOException {
        SceneGraph scene = new SceneGraph(new JmeSiteFrame(0, 0, 0), assets);
        BuildingNames names = new BuildingNames(scene, assets, new Camera(640, 480), 3f, 25f);
        names.setShown(true);
        assertThat(names.node().getQuantity()).isZero();
        GltfBuilder b = new GltfBuilder();
        int m = b.addMaterial(Material.opaque("facade", 0.8f, 0.8f, 0.8f));
        b.addNode(new org.indoorar.gltf.Node("LB", List.of(), null, null, null, b.addMesh(Mesh.of("LB", roof(0, 40, m))),
                -1, java.util.Map.of("name", "J.W. McConnell Building")));
        Path f = dir.resolve("lb.glb");
        b.write(f);
        scene.load(new GlbLoader(assets), f);
        assertThat(names.refresh()).isEqualTo(1);
        assertThat(names.node().getChild(0).getName()).isEqualTo("building-name:J.W. McConnell Building");
    }

    @Test
    void aShortNameIsTheBuildingCode() {
        assertThat(BuildingNames.shortName("H - Henry F. Hall Building", "way_1")).isEqualTo("H");
        assertThat(BuildingNames.shortName("Concordia Vanier Library (VL)", "way_2")).isEqualTo("VL");
        assertThat(BuildingNames.shortName("Engineering Annex", "EA")).isEqualTo("EA");
        assertThat(BuildingNames.shortName("Solar House", "way_103892933")).isNull();
    }

    @Test
    void aTwoLetterCaptionStaysOnOneLine() {
        Camera cam = new Camera(800, 600);
        for (String text : List.of("MB", "H", "TD", "GM", "EV", "LB")) {
            Node c = Captions.create(assets, text, com.jme3.math.ColorRGBA.White, new Vector3f(), 1f, cam, 25f, null);
            com.jme3.font.BitmapText t = (com.jme3.font.BitmapText) ((Node) c.getChild("caption-text")).getChild(0);
            assertThat(t.getLineCount()).as(text).isEqualTo(1);
        }
    }

    @Test
    void whereNamesWouldOverlapTheBiggestBuildingKeepsItsFullNameAndTheOtherItsCode() throws IOException {
        Origin o = new Origin(0, 0, 0, null);
        GltfBuilder b = new GltfBuilder().origin(o);
        int m = b.addMaterial(Material.opaque("facade", 0.8f, 0.8f, 0.8f));
        // two buildings side by side, the first twice as big
        float[] big = {0, 0, 20, 40, 0, 20, 40, 30, -20, 0, 30, -20};
        float[] small = {160, 0, 10, 180, 0, 10, 180, 30, -10, 160, 30, -10};
        float[] n = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
        b.addNode(new org.indoorar.gltf.Node("LB", List.of(), null, null, null, b.addMesh(Mesh.of("LB",
                Primitive.triangles(big, n, new int[] {0, 1, 2, 0, 2, 3}, m))), -1,
                java.util.Map.of("name", "LB - J. W. McConnell Building (Library Building)")));
        b.addNode(new org.indoorar.gltf.Node("GM", List.of(), null, null, null, b.addMesh(Mesh.of("GM",
                Primitive.triangles(small, n, new int[] {0, 1, 2, 0, 2, 3}, m))), -1,
                java.util.Map.of("name", "GM - Guy Metro Building")));
        Path f = dir.resolve("two.glb");
        b.write(f);
        SceneGraph scene = new SceneGraph(new JmeSiteFrame(0, 0, 0), assets);
        scene.load(new GlbLoader(assets), f);
        Camera cam = new Camera(800, 600);
        cam.setFrustumPerspective(50, 800 / 600f, 1, 5000);
        // 300 m away the full names (about 500 and 250 px wide) would overlap, "GM" (40 px) does not
        cam.setLocation(new Vector3f(95, 120, 300));
        cam.lookAt(new Vector3f(95, 30, 0), Vector3f.UNIT_Y);
        BuildingNames names = new BuildingNames(scene, assets, cam, 3f, 25f);
        names.setShown(true);
        assertThat(names.node().getQuantity()).isEqualTo(4); // full and short for each
        scene.update(0);
        names.node().getControl(LabelDeclutter.class).declutter();
        List<String> shown = names.node().getChildren().stream()
                .filter(c -> c.getCullHint() != Spatial.CullHint.Always).map(Spatial::getName).toList();
        assertThat(shown).containsExactlyInAnyOrder("building-name:LB - J. W. McConnell Building (Library Building)",
                "building-name:GM");
        assertThat(names.node().getControl(LabelDeclutter.class).hidden()).isZero();
    }
}
