package org.indoorar.gltf.io;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.AlphaMode;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.GltfLimits;
import org.indoorar.gltf.Texture.TextureTransform;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfAsset;
import org.indoorar.gltf.model.GltfBuffer;
import org.indoorar.gltf.model.GltfBufferView;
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
 * Reads the JSON of a glTF 2.0 document into the typed {@link Gltf} model with Jackson's strict
 * streaming parser: standard JSON only (no {@code +1}, {@code 01}, {@code \q}, comments or
 * trailing commas), no duplicate keys, at most {@link GltfLimits#MAX_JSON_NESTING} levels of
 * nesting, finite numbers. Each error names the line and column in the JSON chunk and the glTF
 * path of the value. Does not check references between objects: {@link
 * org.indoorar.gltf.model.GltfChecks} does.
 */
public final class GltfJsonReader {

    private static final JsonFactory JSON = JsonFactory.builder()
            .streamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(GltfLimits.MAX_JSON_NESTING).build())
            .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
            .build();

    private final JsonCursor in;

    private GltfJsonReader(JsonCursor in) {
        this.in = in;
    }

    /**
     * Parses the JSON text in {@code bytes[offset .. offset + length)} (UTF-8).
     *
     * @param file the file it comes from, for messages
     * @throws GltfException when it is not JSON or not a glTF document
     */
    public static Gltf read(Path file, byte[] bytes, int offset, int length) {
        try (JsonParser p = JSON.createParser(bytes, offset, length)) {
            JsonCursor c = new JsonCursor(file, p);
            try {
                if (p.nextToken() != JsonToken.START_OBJECT) {
                    throw c.error("expected the glTF object, got " + (p.currentToken() == null ? "nothing"
                            : p.getText()));
                }
                Gltf g = new GltfJsonReader(c).root();
                if (p.nextToken() != null) {
                    throw c.error("content after the glTF object");
                }
                return g;
            } catch (StreamConstraintsException e) {
                JsonLocation l = p.currentLocation();
                throw GltfException.inJson(file, l.getLineNr(), l.getColumnNr(), "the JSON nests more than "
                        + GltfLimits.MAX_JSON_NESTING + " levels deep (the limit)", e);
            } catch (JsonProcessingException e) {
                JsonLocation l = e.getLocation() != null ? e.getLocation() : p.currentLocation();
                throw GltfException.inJson(file, l.getLineNr(), l.getColumnNr(), "not valid JSON: " + plain(e), e);
            }
        } catch (IOException e) {
            // a byte array cannot fail to be read: only the parser's own errors are left
            throw GltfException.inJson(file, 0, 0, "not valid JSON: " + e.getMessage(), e);
        }
    }

    /** Jackson's message without its hints at parser features the user cannot switch on. */
    private static String plain(JsonProcessingException e) {
        String m = e.getOriginalMessage();
        int hint = m.indexOf(": enable `");
        if (hint < 0) {
            hint = m.indexOf("; enable `");
        }
        m = hint >= 0 ? m.substring(0, hint) : m;
        int nl = m.indexOf('\n');
        return nl >= 0 ? m.substring(0, nl) : m;
    }

    private Gltf root() throws IOException {
        GltfAsset[] asset = {null};
        List<String> used = new ArrayList<>();
        List<String> required = new ArrayList<>();
        int[] scene = {-1};
        int[] skins = {0};
        int[] animations = {0};
        List<GltfScene> scenes = new ArrayList<>();
        List<GltfNode> nodes = new ArrayList<>();
        List<GltfMesh> meshes = new ArrayList<>();
        List<GltfMaterial> materials = new ArrayList<>();
        List<GltfTexture> textures = new ArrayList<>();
        List<GltfImage> images = new ArrayList<>();
        List<GltfSampler> samplers = new ArrayList<>();
        List<GltfAccessor> accessors = new ArrayList<>();
        List<GltfBufferView> views = new ArrayList<>();
        List<GltfBuffer> buffers = new ArrayList<>();
        List<GltfCamera> cameras = new ArrayList<>();
        List<GltfLight> lights = new ArrayList<>();
        in.object(name -> {
            switch (name) {
                case "asset" -> asset[0] = asset();
                case "extensionsUsed" -> used.addAll(in.strings());
                case "extensionsRequired" -> required.addAll(in.strings());
                case "scene" -> scene[0] = in.index();
                case "scenes" -> scenes.addAll(in.array(this::scene));
                case "nodes" -> nodes.addAll(in.array(this::node));
                case "meshes" -> meshes.addAll(in.array(this::mesh));
                case "materials" -> materials.addAll(in.array(this::material));
                case "textures" -> textures.addAll(in.array(this::texture));
                case "images" -> images.addAll(in.array(this::image));
                case "samplers" -> samplers.addAll(in.array(this::sampler));
                case "accessors" -> accessors.addAll(in.array(this::accessor));
                case "bufferViews" -> views.addAll(in.array(this::bufferView));
                case "buffers" -> buffers.addAll(in.array(this::buffer));
                case "cameras" -> cameras.addAll(in.array(this::camera));
                case "skins" -> skins[0] = in.count();
                case "animations" -> animations[0] = in.count();
                case "extensions" -> in.object(ext -> {
                    if (ext.equals("KHR_lights_punctual")) {
                        in.object(k -> {
                            if (k.equals("lights")) {
                                lights.addAll(in.array(this::light));
                            } else {
                                in.skip();
                            }
                        });
                    } else {
                        in.skip();
                    }
                });
                default -> in.skip();
            }
        });
        return new Gltf(asset[0], used, required, scene[0], scenes, nodes, meshes, materials, textures, images,
                samplers, accessors, views, buffers, cameras, lights, skins[0], animations[0]);
    }

    private GltfAsset asset() throws IOException {
        JsonPosition at = in.position();
        String[] s = {null, null};
        Map<String, Object> extras = new LinkedHashMap<>();
        in.object(name -> {
            switch (name) {
                case "version" -> s[0] = in.string();
                case "generator" -> s[1] = in.string();
                case "extras" -> extras.putAll(in.freeObject());
                default -> in.skip();
            }
        });
        if (s[0] == null) {
            throw in.error(at, "no version");
        }
        return new GltfAsset(s[0], s[1], extras, at);
    }

    private GltfScene scene() throws IOException {
        JsonPosition at = in.position();
        String[] name = {null};
        List<Integer> roots = new ArrayList<>();
        Map<String, Object> extras = new LinkedHashMap<>();
        in.object(k -> {
            switch (k) {
                case "name" -> name[0] = in.string();
                case "nodes" -> roots.addAll(in.indices());
                case "extras" -> extras.putAll(in.freeObject());
                default -> in.skip();
            }
        });
        return new GltfScene(name[0], roots, extras, at);
    }

    private GltfNode node() throws IOException {
        JsonPosition at = in.position();
        String[] name = {null};
        List<Integer> children = new ArrayList<>();
        double[][] trs = new double[4][]; // matrix, translation, rotation, scale
        int[] refs = {-1, -1, -1}; // mesh, camera, light
        Map<String, Object> extras = new LinkedHashMap<>();
        in.object(k -> {
            switch (k) {
                case "name" -> name[0] = in.string();
                case "children" -> children.addAll(in.indices());
                case "matrix" -> trs[0] = in.numbers(16);
                case "translation" -> trs[1] = in.numbers(3);
                case "rotation" -> trs[2] = in.numbers(4);
                case "scale" -> trs[3] = in.numbers(3);
                case "mesh" -> refs[0] = in.index();
                case "camera" -> refs[1] = in.index();
                case "extensions" -> in.object(ext -> {
                    if (ext.equals("KHR_lights_punctual")) {
                        in.object(l -> {
                            if (l.equals("light")) {
                                refs[2] = in.index();
                            } else {
                                in.skip();
                            }
                        });
                    } else {
                        in.skip();
                    }
                });
                case "extras" -> extras.putAll(in.freeObject());
                default -> in.skip();
            }
        });
        return new GltfNode(name[0], children, trs[0], trs[1], trs[2], trs[3], refs[0], refs[1], refs[2], extras, at);
    }

    private GltfMesh mesh() throws IOException {
        JsonPosition at = in.position();
        String[] name = {null};
        List<GltfPrimitive> prims = new ArrayList<>();
        in.object(k -> {
            switch (k) {
                case "name" -> name[0] = in.string();
                case "primitives" -> prims.addAll(in.array(this::primitive));
                default -> in.skip();
            }
        });
        return new GltfMesh(name[0], prims, at);
    }

    private GltfPrimitive primitive() throws IOException {
        JsonPosition at = in.position();
        Map<String, Integer> attributes = new LinkedHashMap<>();
        int[] v = {-1, -1, GltfPrimitive.TRIANGLES}; // indices, material, mode
        boolean[] targets = {false};
        in.object(k -> {
            switch (k) {
                case "attributes" -> in.object(a -> attributes.put(a, in.index()));
                case "indices" -> v[0] = in.index();
                case "material" -> v[1] = in.index();
                case "mode" -> v[2] = in.code();
                case "targets" -> {
                    targets[0] = true;
                    in.skip();
                }
                default -> in.skip();
            }
        });
        return new GltfPrimitive(attributes, v[0], v[1], v[2], targets[0], at);
    }

    private GltfAccessor accessor() throws IOException {
        JsonPosition at = in.position();
        long[] v = {-1, 0, -1, -1}; // bufferView, byteOffset, componentType, count
        String[] type = {null};
        double[][] bounds = new double[2][];
        boolean[] flags = {false, false}; // normalized, sparse
        in.object(k -> {
            switch (k) {
                case "bufferView" -> v[0] = in.index();
                case "byteOffset" -> v[1] = in.length();
                case "componentType" -> v[2] = in.code();
                case "count" -> v[3] = in.index();
                case "type" -> type[0] = in.string();
                case "min" -> bounds[0] = in.numbers(-1);
                case "max" -> bounds[1] = in.numbers(-1);
                case "normalized" -> flags[0] = in.bool();
                case "sparse" -> {
                    flags[1] = true;
                    in.skip();
                }
                default -> in.skip();
            }
        });
        if (v[2] < 0 || v[3] < 0 || type[0] == null) {
            throw in.error(at, "an accessor needs componentType, count and type");
        }
        return new GltfAccessor((int) v[0], v[1], (int) v[2], flags[0], (int) v[3], type[0], bounds[0], bounds[1],
                flags[1], at);
    }

    private GltfBufferView bufferView() throws IOException {
        JsonPosition at = in.position();
        long[] v = {-1, 0, -1, 0, 0}; // buffer, byteOffset, byteLength, byteStride, target
        in.object(k -> {
            switch (k) {
                case "buffer" -> v[0] = in.index();
                case "byteOffset" -> v[1] = in.length();
                case "byteLength" -> v[2] = in.length();
                case "byteStride" -> v[3] = in.index();
                case "target" -> v[4] = in.code();
                default -> in.skip();
            }
        });
        if (v[0] < 0 || v[2] < 0) {
            throw in.error(at, "a buffer view needs buffer and byteLength");
        }
        return new GltfBufferView((int) v[0], v[1], v[2], (int) v[3], (int) v[4], at);
    }

    private GltfBuffer buffer() throws IOException {
        JsonPosition at = in.position();
        long[] length = {-1};
        String[] uri = {null};
        in.object(k -> {
            switch (k) {
                case "byteLength" -> length[0] = in.length();
                case "uri" -> uri[0] = in.string();
                default -> in.skip();
            }
        });
        if (length[0] < 0) {
            throw in.error(at, "a buffer needs byteLength");
        }
        return new GltfBuffer(length[0], uri[0], at);
    }

    private GltfMaterial material() throws IOException {
        JsonPosition at = in.position();
        String[] name = {null};
        double[][] colours = {{1, 1, 1, 1}, null}; // base, emissive
        GltfTextureRef[] tex = {null};
        double[] f = {1, 1, 0.5}; // metallic, roughness, alphaCutoff
        AlphaMode[] mode = {AlphaMode.OPAQUE};
        boolean[] flags = {false, false}; // doubleSided, unlit
        in.object(k -> {
            switch (k) {
                case "name" -> name[0] = in.string();
                case "pbrMetallicRoughness" -> in.object(p -> {
                    switch (p) {
                        case "baseColorFactor" -> colours[0] = in.numbers(4);
                        case "baseColorTexture" -> tex[0] = textureRef();
                        case "metallicFactor" -> f[0] = in.number();
                        case "roughnessFactor" -> f[1] = in.number();
                        default -> in.skip();
                    }
                });
                case "emissiveFactor" -> colours[1] = in.numbers(3);
                case "alphaMode" -> {
                    String m = in.string();
                    try {
                        mode[0] = AlphaMode.valueOf(m);
                    } catch (IllegalArgumentException e) {
                        throw in.error("alphaMode " + m + " is not OPAQUE, BLEND or MASK");
                    }
                }
                case "alphaCutoff" -> f[2] = in.number();
                case "doubleSided" -> flags[0] = in.bool();
                case "extensions" -> in.object(ext -> {
                    if (ext.equals("KHR_materials_unlit")) {
                        flags[1] = true;
                    }
                    in.skip();
                });
                default -> in.skip();
            }
        });
        return new GltfMaterial(name[0], colours[0], tex[0], f[0], f[1], colours[1], mode[0], f[2], flags[0], flags[1],
                at);
    }

    private GltfTextureRef textureRef() throws IOException {
        JsonPosition at = in.position();
        int[] v = {-1, 0}; // index, texCoord
        TextureTransform[] tt = {null};
        in.object(k -> {
            switch (k) {
                case "index" -> v[0] = in.index();
                case "texCoord" -> v[1] = in.index();
                case "extensions" -> in.object(ext -> {
                    if (ext.equals("KHR_texture_transform")) {
                        tt[0] = textureTransform();
                    } else {
                        in.skip();
                    }
                });
                default -> in.skip();
            }
        });
        if (v[0] < 0) {
            throw in.error(at, "a texture reference needs an index");
        }
        return new GltfTextureRef(v[0], v[1], tt[0], at);
    }

    private TextureTransform textureTransform() throws IOException {
        double[][] v = {{0, 0}, {1, 1}};
        double[] rotation = {0};
        in.object(k -> {
            switch (k) {
                case "offset" -> v[0] = in.numbers(2);
                case "scale" -> v[1] = in.numbers(2);
                case "rotation" -> rotation[0] = in.number();
                default -> in.skip();
            }
        });
        return new TextureTransform((float) v[0][0], (float) v[0][1], (float) rotation[0], (float) v[1][0],
                (float) v[1][1]);
    }

    private GltfTexture texture() throws IOException {
        JsonPosition at = in.position();
        int[] v = {-1, -1}; // sampler, source
        in.object(k -> {
            switch (k) {
                case "sampler" -> v[0] = in.index();
                case "source" -> v[1] = in.index();
                default -> in.skip();
            }
        });
        return new GltfTexture(v[0], v[1], at);
    }

    private GltfImage image() throws IOException {
        JsonPosition at = in.position();
        String[] s = {null, null, null}; // name, uri, mimeType
        int[] view = {-1};
        in.object(k -> {
            switch (k) {
                case "name" -> s[0] = in.string();
                case "uri" -> s[1] = in.string();
                case "mimeType" -> s[2] = in.string();
                case "bufferView" -> view[0] = in.index();
                default -> in.skip();
            }
        });
        return new GltfImage(s[0], s[1], view[0], s[2], at);
    }

    private GltfSampler sampler() throws IOException {
        JsonPosition at = in.position();
        int[] v = {0, 0, 0, 0};
        in.object(k -> {
            switch (k) {
                case "magFilter" -> v[0] = in.code();
                case "minFilter" -> v[1] = in.code();
                case "wrapS" -> v[2] = in.code();
                case "wrapT" -> v[3] = in.code();
                default -> in.skip();
            }
        });
        return new GltfSampler(v[0], v[1], v[2], v[3], at);
    }

    private GltfCamera camera() throws IOException {
        JsonPosition at = in.position();
        String[] s = {null, null}; // name, type
        GltfCamera.Perspective[] persp = {null};
        in.object(k -> {
            switch (k) {
                case "name" -> s[0] = in.string();
                case "type" -> s[1] = in.string();
                case "perspective" -> {
                    double[] v = {Double.NaN, Double.NaN, 0, 0}; // yfov, znear, zfar, aspectRatio
                    in.object(p -> {
                        switch (p) {
                            case "yfov" -> v[0] = in.number();
                            case "znear" -> v[1] = in.number();
                            case "zfar" -> v[2] = in.number();
                            case "aspectRatio" -> v[3] = in.number();
                            default -> in.skip();
                        }
                    });
                    persp[0] = new GltfCamera.Perspective(v[0], v[1], v[2], v[3]);
                }
                default -> in.skip();
            }
        });
        if (s[1] == null) {
            throw in.error(at, "a camera needs a type");
        }
        return new GltfCamera(s[0], s[1], persp[0], at);
    }

    private GltfLight light() throws IOException {
        JsonPosition at = in.position();
        String[] s = {null, null}; // name, type
        double[][] colour = {{1, 1, 1}};
        double[] v = {1, 0, 0, Math.PI / 4}; // intensity, range, inner, outer
        in.object(k -> {
            switch (k) {
                case "name" -> s[0] = in.string();
                case "type" -> s[1] = in.string();
                case "color" -> colour[0] = in.numbers(3);
                case "intensity" -> v[0] = in.number();
                case "range" -> v[1] = in.number();
                case "spot" -> in.object(p -> {
                    switch (p) {
                        case "innerConeAngle" -> v[2] = in.number();
                        case "outerConeAngle" -> v[3] = in.number();
                        default -> in.skip();
                    }
                });
                default -> in.skip();
            }
        });
        if (s[1] == null) {
            throw in.error(at, "a light needs a type");
        }
        return new GltfLight(s[0], s[1], colour[0], v[0], v[1], v[2], v[3], at);
    }
}
