package org.indoorar.scene.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Spatial;
import java.io.IOException;
import org.indoorar.common.error.InputException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.place.Placement;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SceneGraphTest {

    @TempDir
    Path dir;

    private final DesktopAssetManager assets = new DesktopAssetManager(true);

    static Geometry geometryOf(Spatial root, String id) {
        Spatial s = ElementIds.find(root, id);
        assertThat(s).as("element " + id).isNotNull();
        Geometry[] g = {null};
        s.depthFirstTraversal(x -> {
            if (g[0] == null && x instanceof Geometry geo) {
                g[0] = geo;
            }
        });
        return g[0];
    }

    @Test
    void loadsGlbWithElementIdsPlacedInTheSiteFrame() throws IOException {
        SceneGraph sg = new SceneGraph(new JmeSiteFrame(300_000, 5_000_000, 0), assets);
        LoadedModel m = sg.load(new GlbLoader(assets), TestModels.room(dir, false));
        assertThat(m.elementIds()).containsExactlyInAnyOrder("Room-1", "W-1", "F-1");
        assertThat(m.triangles()).isEqualTo(4);
        assertThat(m.origin()).isEqualTo(TestModels.ROOM_ORIGIN);
        sg.update(0);
        Geometry wall = geometryOf(sg.model(), "W-1");
        assertThat(ElementIds.of(wall)).isEqualTo("W-1");
        // The wall's corner (x=5.25, y=3, z=-4) of the glTF sits at world (300015.25, 5000024, 23).
        Vector3f corner = wall.localToWorld(new Vector3f(5.25f, 3, -4), null);
        Vec3 world = sg.site().jmeToWorld(corner);
        assertThat(world.x()).isCloseTo(300_015.25, within(1e-4));
        assertThat(world.y()).isCloseTo(5_000_024.0, within(1e-4));
        assertThat(world.z()).isCloseTo(23.0, within(1e-4));
    }

    @Test
    void placementBesideTheModelIsApplied() throws IOException {
        Path file = dir.resolve("cad.glb");
        Files.copy(TestModels.room(dir, false), file);
        // No glTF origin copy: the room file has an origin; use a model whose origin is none instead.
        org.indoorar.gltf.GltfBuilder b = new org.indoorar.gltf.GltfBuilder();
        int mat = b.addMaterial(org.indoorar.gltf.Material.opaque("m", 1, 1, 1));
        int mesh = b.addMesh(org.indoorar.gltf.Mesh.of("q", TestModels.quad(new float[] {0, 0, 0, 2, 0, 0, 2, 0, -2, 0, 0, -2},
                new float[] {0, 1, 0}, mat)));
        b.addNode(org.indoorar.gltf.Node.ofMesh("Slab", mesh));
        b.write(file);
        // model x axis turned 90 deg counter-clockwise (toward north), scale 2, at (300100, 5000200, 10)
        new Placement(Math.PI / 2, 2, 300_100, 5_000_200, 10, false).save(file);
        SceneGraph sg = new SceneGraph(new JmeSiteFrame(300_000, 5_000_000, 0), assets);
        sg.load(new GlbLoader(assets), file);
        sg.update(0);
        Geometry slab = geometryOf(sg.model(), "Slab");
        Placement p = Placement.load(file);
        double[] expected = p.toWorld(2, 0, 0);
        Vec3 got = sg.site().jmeToWorld(slab.localToWorld(new Vector3f(2, 0, 0), null));
        assertThat(got.x()).isCloseTo(expected[0], within(1e-4));
        assertThat(got.y()).isCloseTo(expected[1], within(1e-4));
        assertThat(got.z()).isCloseTo(expected[2], within(1e-4));
        assertThat(expected[1]).isCloseTo(5_000_204, within(1e-6));
    }

    /**
     * A .glb whose own origin is far from the world's (a VRML model in world coordinates) placed by
     * a placement: the origin and the translation cancel, which they must do in double. They were
     * each rounded to floats (N 5,039,511.305 became 5,039,511.5) and the model moved by 0.2 m.
     */
    @Test
    void aPlacedModelWithAFarOriginKeepsItsMillimetres() throws IOException {
        Path file = dir.resolve("far.glb");
        org.indoorar.gltf.GltfBuilder b = new org.indoorar.gltf.GltfBuilder()
                .origin(new org.indoorar.gltf.Origin(298_712.4, 5_039_511.305, 74, "EPSG:32188"));
        int mat = b.addMaterial(org.indoorar.gltf.Material.opaque("m", 1, 1, 1));
        int mesh = b.addMesh(org.indoorar.gltf.Mesh.of("q", TestModels.quad(new float[] {0, 0, 0, 2, 0, 0, 2, 0, -2, 0, 0, -2},
                new float[] {0, 1, 0}, mat)));
        b.addNode(org.indoorar.gltf.Node.ofMesh("Slab", mesh));
        b.write(file);
        // The model's frame is the world less 298,000 m east and 5,039,000 m north, turned 10 degrees.
        Placement p = new Placement(Math.toRadians(10), 1, 298_000, 5_039_000, 0, false);
        p.save(file);
        SceneGraph sg = new SceneGraph(new JmeSiteFrame(p.toWorld(298_712.4, 74, -5_039_511.305)[0],
                p.toWorld(298_712.4, 74, -5_039_511.305)[1], 74), assets);
        sg.load(new GlbLoader(assets), file);
        sg.update(0);
        Geometry slab = geometryOf(sg.model(), "Slab");
        double[] expected = p.toWorld(298_712.4 + 2, 74, -5_039_511.305);
        Vec3 got = sg.site().jmeToWorld(slab.localToWorld(new Vector3f(2, 0, 0), null));
        assertThat(got.x()).isCloseTo(expected[0], within(1e-3));
        assertThat(got.y()).isCloseTo(expected[1], within(1e-3));
        assertThat(got.z()).isCloseTo(expected[2], within(1e-3));
    }

    @Test
    void displayStylesChangeMaterialsAndComeBack() throws IOException {
        SceneGraph sg = new SceneGraph(JmeSiteFrame.of(TestModels.ROOM_ORIGIN), assets);
        sg.load(new GlbLoader(assets), TestModels.room(dir, false));
        Geometry wall = geometryOf(sg.model(), "W-1");
        Mesh authoredMesh = wall.getMesh();
        Bucket authoredBucket = wall.getQueueBucket();

        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withMode(DisplayMode.WIREFRAME));
        assertThat(wall.getMaterial().getAdditionalRenderState().isWireframe()).isTrue();

        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withMode(DisplayMode.POINT_CLOUD));
        assertThat(wall.getMesh().getMode()).isEqualTo(Mesh.Mode.Points);
        assertThat(wall.getMaterial().getMaterialDef().getAssetName()).contains("Unshaded");
        assertThat(authoredMesh.getMode()).isEqualTo(Mesh.Mode.Triangles);

        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withTransparency(0.75));
        assertThat(wall.getMesh()).isSameAs(authoredMesh);
        assertThat(wall.getMaterial().getAdditionalRenderState().isWireframe()).isFalse();
        ColorRGBA c = BranchStyler.baseColor(wall.getMaterial());
        assertThat(c.a).isCloseTo(0.25f, within(1e-6f));
        assertThat(c.r).isCloseTo(1f, within(1e-6f));
        assertThat(wall.getMaterial().getAdditionalRenderState().getBlendMode()).isEqualTo(BlendMode.Alpha);
        assertThat(wall.getQueueBucket()).isEqualTo(Bucket.Transparent);

        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false));
        assertThat(wall.getMaterial().getMaterialDef().getAssetName()).contains("Unshaded");
        assertThat(((ColorRGBA) wall.getMaterial().getParam("Color").getValue()).r).isEqualTo(1f);

        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withTransparency(1));
        assertThat(sg.model().getCullHint()).isEqualTo(Spatial.CullHint.Always);
        assertThat(sg.augmentation().getCullHint()).isNotEqualTo(Spatial.CullHint.Always);

        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT);
        assertThat(wall.getQueueBucket()).isEqualTo(authoredBucket);
        assertThat(BranchStyler.baseColor(wall.getMaterial()).a).isEqualTo(1f);
        assertThatThrownBy(() -> DisplayStyle.DEFAULT.withTransparency(1.5)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void lightsSwitchOffAndOn() {
        SceneGraph sg = new SceneGraph(JmeSiteFrame.identity(), assets);
        int n = sg.model().getLocalLightList().size();
        assertThat(n).isEqualTo(3);
        sg.setLightsOn(false);
        assertThat(sg.model().getLocalLightList().size()).isZero();
        assertThat(sg.augmentation().getLocalLightList().size()).isZero();
        sg.setLightsOn(true);
        assertThat(sg.model().getLocalLightList().size()).isEqualTo(3);
    }

    @Test
    void badFilesGiveClearErrors() throws IOException {
        GlbLoader loader = new GlbLoader(assets);
        assertThatThrownBy(() -> loader.load(dir.resolve("missing.glb"))).isInstanceOf(InputException.class)
                .hasMessageContaining("missing.glb");
        Path junk = dir.resolve("junk.glb");
        Files.writeString(junk, "not a glb at all");
        assertThatThrownBy(() -> loader.load(junk)).isInstanceOf(InputException.class).hasMessageContaining("junk.glb")
                .hasMessageContaining("byte 0: not a glTF binary");
    }
}
