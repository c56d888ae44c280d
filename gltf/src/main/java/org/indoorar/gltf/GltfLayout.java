package org.indoorar.gltf;

import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAsset;
import org.indoorar.gltf.model.GltfBuffer;
import org.indoorar.gltf.model.GltfCamera;
import org.indoorar.gltf.model.GltfImage;
import org.indoorar.gltf.model.GltfLight;
import org.indoorar.gltf.model.GltfMaterial;
import org.indoorar.gltf.model.GltfMesh;
import org.indoorar.gltf.model.GltfNode;
import org.indoorar.gltf.model.GltfPrimitive;
import org.indoorar.gltf.model.GltfSampler;
import org.indoorar.gltf.model.GltfScene;
import org.indoorar.gltf.model.GltfTexture;
import org.indoorar.gltf.model.GltfTextureRef;
import org.indoorar.gltf.model.JsonPosition;

/**
 * Turns what a {@link GltfBuilder} collected into a glTF document and the BIN chunk's parts:
 * materials with their textures, images and samplers (an image used twice is stored once),
 * meshes with their accessors in the shared {@link BufferPools}, nodes, scenes, cameras and
 * lights. Called once per write, after the builder has checked its indices.
 */
final class GltfLayout {

    private static final JsonPosition NONE = JsonPosition.NONE;
    private static final int FLOAT = 5126;
    private static final int UNSIGNED_SHORT = 5123;
    private static final int UNSIGNED_INT = 5125;

    /** What the builder collected. */
    record Contents(List<Material> materials, List<Mesh> meshes, List<Node> nodes, List<Light> lights,
                    List<Camera> cameras, List<String> sceneNames, List<List<Integer>> sceneRoots,
                    Map<String, Object> assetExtras, Origin origin, String generator, int[] parents) {
    }

    /** The document and the BIN chunk's parts in file order. */
    record Result(Gltf gltf, List<BinParts.Part> parts, long binLength) {
    }

    private final Contents c;
    private final BufferPools pools = new BufferPools();
    private final List<GltfImage> images = new ArrayList<>();
    private final List<GltfTexture> textures = new ArrayList<>();
    private final List<GltfSampler> samplers = new ArrayList<>();
    private boolean textureTransformUsed;

    private GltfLayout(Contents c) {
        this.c = c;
    }

    static Result of(Contents c) {
        return new GltfLayout(c).layOut();
    }

    private Result layOut() {
        List<GltfMaterial> materials = materials();
        List<GltfMesh> meshes = meshes();
        pools.layOut();
        Map<String, Object> originExtras = new LinkedHashMap<>();
        Origin o = c.origin();
        originExtras.put(Origin.KEY, new double[] {o.easting(), o.northing(), o.height()});
        if (o.crs() != null) {
            originExtras.put(Origin.CRS_KEY, o.crs());
        }
        Map<String, Object> assetExtras = new LinkedHashMap<>(originExtras);
        assetExtras.putAll(c.assetExtras());
        List<String> used = new ArrayList<>();
        if (!c.lights().isEmpty()) {
            used.add("KHR_lights_punctual");
        }
        if (textureTransformUsed) {
            used.add("KHR_texture_transform");
        }
        long bin = pools.length();
        Gltf g = new Gltf(new GltfAsset("2.0", c.generator(), assetExtras, NONE), used, List.of(), 0,
                scenes(originExtras), nodes(), meshes, materials, textures, images, samplers, pools.accessors(),
                pools.views(), bin > 0 ? List.of(new GltfBuffer(bin, null, NONE)) : List.of(), cameras(), lights(),
                0, 0);
        return new Result(g, pools.parts(), bin);
    }

    private List<GltfMaterial> materials() {
        Map<byte[], Integer> imageIndex = new IdentityHashMap<>();
        Map<String, Integer> samplerIndex = new LinkedHashMap<>();
        List<GltfMaterial> out = new ArrayList<>();
        for (Material m : c.materials()) {
            GltfTextureRef ref = null;
            Texture t = m.texture();
            if (t != null) {
                Integer img = imageIndex.get(t.image());
                if (img == null) {
                    int view = pools.addView(new BinParts.BytesPart(t.image()));
                    images.add(new GltfImage(null, null, view, t.mimeType(), NONE));
                    img = images.size() - 1;
                    imageIndex.put(t.image(), img);
                }
                String samplerKey = t.repeatS() + "/" + t.repeatT();
                Integer sampler = samplerIndex.get(samplerKey);
                if (sampler == null) {
                    samplers.add(new GltfSampler(GltfSampler.LINEAR, GltfSampler.LINEAR_MIPMAP_LINEAR,
                            t.repeatS() ? GltfSampler.REPEAT : GltfSampler.CLAMP_TO_EDGE,
                            t.repeatT() ? GltfSampler.REPEAT : GltfSampler.CLAMP_TO_EDGE, NONE));
                    sampler = samplers.size() - 1;
                    samplerIndex.put(samplerKey, sampler);
                }
                textures.add(new GltfTexture(sampler, img, NONE));
                ref = new GltfTextureRef(textures.size() - 1, 0, t.transform(), NONE);
                textureTransformUsed |= t.transform() != null;
            }
            out.add(new GltfMaterial(m.name(), BufferPools.doubles(m.baseColor()), ref,
                    BufferPools.shortest(m.metallic()), BufferPools.shortest(m.roughness()),
                    BufferPools.doubles(m.emissive()), m.alphaMode(), BufferPools.shortest(m.alphaCutoff()),
                    m.doubleSided(), false, NONE));
        }
        return out;
    }

    private List<GltfMesh> meshes() {
        List<GltfMesh> out = new ArrayList<>();
        for (Mesh m : c.meshes()) {
            List<GltfPrimitive> prims = new ArrayList<>();
            for (Primitive p : m.primitives()) {
                Map<String, Integer> attrs = new LinkedHashMap<>();
                int n = p.vertexCount();
                attrs.put("POSITION", pools.accessor(BufferPools.Pool.VEC3, new BinParts.FloatPart(p.positions()),
                        FLOAT, n, "VEC3", minMax(p.positions())));
                if (p.normals() != null) {
                    attrs.put("NORMAL", pools.accessor(BufferPools.Pool.VEC3, new BinParts.FloatPart(p.normals()),
                            FLOAT, n, "VEC3", null));
                }
                if (p.texcoords() != null) {
                    attrs.put("TEXCOORD_0", pools.accessor(BufferPools.Pool.VEC2,
                            new BinParts.FloatPart(p.texcoords()), FLOAT, n, "VEC2", null));
                }
                if (p.colors() != null) {
                    attrs.put("COLOR_0", pools.accessor(BufferPools.Pool.VEC4, new BinParts.FloatPart(p.colors()),
                            FLOAT, n, "VEC4", null));
                }
                int indices = -1;
                if (p.indices() != null) {
                    boolean small = n <= 65535;
                    indices = pools.accessor(small ? BufferPools.Pool.INDEX16 : BufferPools.Pool.INDEX32,
                            new BinParts.IndexPart(p.indices(), small), small ? UNSIGNED_SHORT : UNSIGNED_INT,
                            p.indices().length, "SCALAR", null);
                }
                prims.add(new GltfPrimitive(attrs, indices, p.material(), p.mode().code(), false, NONE));
            }
            out.add(new GltfMesh(m.name(), prims, NONE));
        }
        return out;
    }

    private List<GltfNode> nodes() {
        List<GltfNode> out = new ArrayList<>();
        for (Node n : c.nodes()) {
            out.add(new GltfNode(n.name(), n.children(), null, n.translation(), n.rotation(), n.scale(), n.mesh(),
                    n.camera(), n.light(), n.extras(), NONE));
        }
        return out;
    }

    /** The scenes added, or one scene of every node that has no parent. */
    private List<GltfScene> scenes(Map<String, Object> originExtras) {
        List<String> names = new ArrayList<>(c.sceneNames());
        List<List<Integer>> roots = new ArrayList<>(c.sceneRoots());
        if (roots.isEmpty()) {
            List<Integer> r = new ArrayList<>();
            for (int i = 0; i < c.nodes().size(); i++) {
                if (c.parents()[i] < 0) {
                    r.add(i);
                }
            }
            names.add("scene");
            roots.add(r);
        }
        List<GltfScene> out = new ArrayList<>();
        for (int i = 0; i < roots.size(); i++) {
            out.add(new GltfScene(names.get(i), roots.get(i), originExtras, NONE));
        }
        return out;
    }

    private List<GltfCamera> cameras() {
        List<GltfCamera> out = new ArrayList<>();
        for (Camera cam : c.cameras()) {
            out.add(new GltfCamera(cam.name(), "perspective", new GltfCamera.Perspective(
                    BufferPools.shortest(cam.yfov()), BufferPools.shortest(cam.znear()),
                    BufferPools.shortest(cam.zfar()), BufferPools.shortest(cam.aspectRatio())), NONE));
        }
        return out;
    }

    private List<GltfLight> lights() {
        List<GltfLight> out = new ArrayList<>();
        for (Light l : c.lights()) {
            out.add(new GltfLight(l.name(), l.type().name().toLowerCase(Locale.ROOT), BufferPools.doubles(l.color()),
                    BufferPools.shortest(l.intensity()), BufferPools.shortest(l.range()),
                    BufferPools.shortest(l.innerConeAngle()), BufferPools.shortest(l.outerConeAngle()), NONE));
        }
        return out;
    }

    private static float[][] minMax(float[] xyz) {
        float[] min = {Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE};
        float[] max = {-Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE};
        for (int i = 0; i < xyz.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                float f = xyz[i + k];
                if (f < min[k]) {
                    min[k] = f;
                }
                if (f > max[k]) {
                    max[k] = f;
                }
            }
        }
        return new float[][] {min, max};
    }
}
