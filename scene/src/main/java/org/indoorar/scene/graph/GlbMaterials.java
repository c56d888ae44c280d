package org.indoorar.scene.graph;

import com.jme3.asset.AssetManager;
import com.jme3.material.Material;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.material.RenderState.FaceCullMode;
import com.jme3.math.ColorRGBA;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.texture.plugins.AWTLoader;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.FloatBuffer;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import org.indoorar.gltf.AlphaMode;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.Texture.TextureTransform;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfImage;
import org.indoorar.gltf.model.GltfMaterial;
import org.indoorar.gltf.model.GltfSampler;
import org.indoorar.gltf.model.GltfTexture;
import org.indoorar.gltf.model.GltfTextureRef;

/**
 * glTF materials as jME materials, one jME material per glTF material (and per lit or unlit use,
 * with or without vertex colours), textures decoded once.
 *
 * <p>Lit surfaces (triangles) get jME's Phong {@code Lighting.j3md}: base colour as diffuse and
 * ambient, a specular highlight from roughness and metalness. Not PBR: jME's PBR material ignores
 * the scene's {@link com.jme3.light.AmbientLight}, so without an environment probe every face
 * turned away from the lights rendered black. A material that gives off light (an emissiveFactor
 * above black: a VRML emissiveColor) gets the same Phong lighting with the emitted colour added
 * ({@link EmissiveLighting}): drawn in its emissive colour with no light on it, brighter by it
 * under lights, as VRML97 and glTF light a material. Lines and points, and KHR_materials_unlit, are
 * unshaded; VRML draws lines and points in their emissive colour, which glTF keeps in the
 * emissive factor.
 *
 * <p>Textures are decoded with ImageIO and not flipped: glTF's texture coordinate (0, 0) is the
 * image's top-left corner, which is where OpenGL puts the first row uploaded.
 */
final class GlbMaterials {

    /** The most pixels an embedded image may have: 8192 x 8192 (256 MiB decoded). */
    static final long MAX_TEXTURE_PIXELS = 8192L * 8192;

    private final AssetManager assets;
    private final Path file;
    private final Gltf g;
    private final GlbBuffers buffers;
    private final Map<Integer, Material> litMaterials = new HashMap<>();
    private final Map<Integer, Material> unlitMaterials = new HashMap<>();
    private final Map<Integer, Texture> textureCache = new HashMap<>();

    GlbMaterials(AssetManager assets, Path file, Gltf gltf, GlbBuffers buffers) {
        this.assets = assets;
        this.file = file;
        this.g = gltf;
        this.buffers = buffers;
    }

    /** True when the material (-1: glTF's default) has KHR_materials_unlit. */
    boolean unlit(int index) {
        return g.material(index).unlit();
    }

    /** True when the material blends with what is behind it. */
    boolean blended(int index) {
        return g.material(index).alphaMode() == AlphaMode.BLEND;
    }

    private GltfException error(GltfMaterial m, String what) {
        return GltfException.inJson(file, m.at().line(), m.at().column(), what);
    }

    private static ColorRGBA color(double[] c, float alpha) {
        return new ColorRGBA((float) c[0], (float) c[1], (float) c[2], alpha);
    }

    /**
     * The jME material of a glTF material.
     *
     * @param index        the material's index, -1 for glTF's default
     * @param lit          a lit surface (triangles), else unshaded (lines, points)
     * @param vertexColors the mesh has COLOR_0 (a define of the shader, so part of the key)
     */
    Material material(int index, boolean lit, boolean vertexColors) {
        int key = index * 2 + (vertexColors ? 1 : 0);
        Map<Integer, Material> cache = lit ? litMaterials : unlitMaterials;
        Material cached = cache.get(key);
        if (cached != null) {
            return cached;
        }
        GltfMaterial gm = g.material(index);
        double[] bc = gm.baseColorFactor();
        ColorRGBA base = new ColorRGBA((float) bc[0], (float) bc[1], (float) bc[2], (float) bc[3]);
        Texture tex = null;
        GltfTextureRef info = gm.baseColorTexture();
        if (info != null) {
            if (info.texCoord() != 0) {
                throw error(gm, "materials[" + index + "]: baseColorTexture uses texCoord " + info.texCoord()
                        + "; only TEXCOORD_0 is read");
            }
            tex = texture(info.index());
        }
        Material m = lit ? lit(gm, base, tex, vertexColors) : unshaded(gm, base, tex, vertexColors);
        if (gm.alphaMode() == AlphaMode.BLEND) {
            m.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
        } else if (gm.alphaMode() == AlphaMode.MASK) {
            m.setFloat("AlphaDiscardThreshold", (float) gm.alphaCutoff());
        }
        m.getAdditionalRenderState().setFaceCullMode(gm.doubleSided() || !lit ? FaceCullMode.Off : FaceCullMode.Back);
        if (gm.name() != null) {
            m.setName(gm.name());
        }
        cache.put(key, m);
        return m;
    }

    private Material lit(GltfMaterial gm, ColorRGBA base, Texture tex, boolean vertexColors) {
        Material m = gm.emits() ? EmissiveLighting.create(assets)
                : new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
        m.setBoolean("UseMaterialColors", true);
        m.setColor("Diffuse", base);
        m.setColor("Ambient", base);
        if (gm.emits()) {
            m.setColor("Emissive", color(gm.emissive(), 1));
        }
        float metal = (float) gm.metallicFactor();
        float rough = (float) gm.roughnessFactor();
        float gloss = (1 - rough) * (1 - rough);
        // Dielectrics have a faint white highlight, metals a strong one in their own colour.
        ColorRGBA spec = ColorRGBA.White.mult(0.25f * gloss).interpolateLocal(base.mult(gloss), metal);
        spec.a = 1;
        m.setColor("Specular", spec);
        m.setFloat("Shininess", 1 + 127 * gloss);
        if (tex != null) {
            m.setTexture("DiffuseMap", tex);
        }
        if (vertexColors) {
            m.setBoolean("UseVertexColor", true);
        }
        return m;
    }

    private Material unshaded(GltfMaterial gm, ColorRGBA base, Texture tex, boolean vertexColors) {
        Material m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
        // VRML draws lines and points in their emissive colour; glTF keeps it in the emissive factor.
        m.setColor("Color", gm.emits() && !gm.unlit() ? color(gm.emissive(), base.a) : base);
        if (tex != null) {
            m.setTexture("ColorMap", tex);
        }
        if (vertexColors) {
            m.setBoolean("VertexColor", true);
        }
        m.setFloat("PointSize", 2f);
        return m;
    }

    private Texture texture(int index) {
        Texture cached = textureCache.get(index);
        if (cached != null) {
            return cached;
        }
        GltfTexture t = g.textures().get(index);
        GltfImage im = g.images().get(t.source());
        BufferedImage img = decode(buffers.bytes(im.bufferView()), "images[" + t.source() + "] (" + im.mimeType() + ")",
                buffers.fileOffset(im.bufferView()));
        Image jme = new AWTLoader().load(img, false);
        Texture2D tex = new Texture2D(jme);
        tex.setName(im.name() != null ? im.name() : "image-" + t.source());
        GltfSampler s = t.sampler() < 0 ? new GltfSampler(0, 0, 0, 0, org.indoorar.gltf.model.JsonPosition.NONE) : g.samplers().get(t.sampler());
        tex.setWrap(Texture.WrapAxis.S, wrap(s.wrapS()));
        tex.setWrap(Texture.WrapAxis.T, wrap(s.wrapT()));
        tex.setMagFilter(s.magFilter() == GltfSampler.NEAREST ? Texture.MagFilter.Nearest : Texture.MagFilter.Bilinear);
        tex.setMinFilter(switch (s.minFilter()) {
            case 9728 -> Texture.MinFilter.NearestNoMipMaps;
            case 9729 -> Texture.MinFilter.BilinearNoMipMaps;
            case 9984 -> Texture.MinFilter.NearestNearestMipMap;
            case 9985 -> Texture.MinFilter.BilinearNearestMipMap;
            case 9986 -> Texture.MinFilter.NearestLinearMipMap;
            default -> Texture.MinFilter.Trilinear;
        });
        textureCache.put(index, tex);
        return tex;
    }

    /**
     * Decodes an embedded image with ImageIO, refusing one of more than {@link #MAX_TEXTURE_PIXELS}
     * before it is decoded (its size is read from its header).
     */
    private BufferedImage decode(byte[] bytes, String what, long at) {
        try (ImageInputStream in = ImageIO.createImageInputStream(new ByteArrayInputStream(bytes))) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) {
                throw GltfException.atByte(file, at, what + ": not an image ImageIO can decode");
            }
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                long pixels = (long) reader.getWidth(0) * reader.getHeight(0);
                if (pixels > MAX_TEXTURE_PIXELS) {
                    throw GltfException.atByte(file, at, what + ": " + reader.getWidth(0) + " x " + reader.getHeight(0)
                            + " pixels, more than the " + MAX_TEXTURE_PIXELS + " (8192 x 8192) a texture may have");
                }
                return reader.read(0);
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            // ImageIO throws IIOException, and for some broken files runtime exceptions from its plugins
            if (e instanceof GltfException g) {
                throw g;
            }
            throw GltfException.atByte(file, at, what + ": cannot be decoded: " + e.getMessage());
        }
    }

    private static Texture.WrapMode wrap(int gl) {
        return switch (gl) {
            case GltfSampler.CLAMP_TO_EDGE -> Texture.WrapMode.EdgeClamp;
            case GltfSampler.MIRRORED_REPEAT -> Texture.WrapMode.MirroredRepeat;
            default -> Texture.WrapMode.Repeat;
        };
    }

    /** KHR_texture_transform of the material's base colour texture, or null. */
    TextureTransform textureTransform(int materialIndex) {
        GltfTextureRef info = g.material(materialIndex).baseColorTexture();
        return info == null ? null : info.transform();
    }

    /** Applies KHR_texture_transform to texture coordinates: uv' = T(offset) R(rotation) S(scale) uv. */
    static void transformUv(FloatBuffer uv, TextureTransform tt) {
        float cos = (float) Math.cos(tt.rotation());
        float sin = (float) Math.sin(tt.rotation());
        for (int i = 0; i < uv.limit(); i += 2) {
            float u = uv.get(i) * tt.scaleU();
            float v = uv.get(i + 1) * tt.scaleV();
            uv.put(i, cos * u + sin * v + tt.offsetU());
            uv.put(i + 1, -sin * u + cos * v + tt.offsetV());
        }
    }
}
