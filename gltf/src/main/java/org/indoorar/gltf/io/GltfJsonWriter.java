package org.indoorar.gltf.io;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.AlphaMode;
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

/**
 * Writes a {@link Gltf} document as compact JSON (UTF-8, one line) with Jackson's generator.
 * Members are written in a fixed order and optional ones only when set; numbers are written as
 * integers when they are whole (below 1e15) and otherwise with {@link Double#toString}, the
 * shortest text that reads back as the same double, so world coordinates keep every digit. NaN and
 * infinities have no JSON form and are refused.
 *
 * <p>Free-form values ({@code extras}) may be Maps (written in iteration order), Lists, primitive
 * {@code double[]}, {@code float[]} and {@code int[]} arrays, Numbers ({@code Float}s with
 * {@link Float#toString}), Strings, Booleans and null.
 */
public final class GltfJsonWriter {

    private static final JsonFactory JSON = new JsonFactory();

    private final JsonGenerator out;

    private GltfJsonWriter(JsonGenerator out) {
        this.out = out;
    }

    /**
     * The JSON text of a document, UTF-8.
     *
     * @throws IllegalArgumentException for a non-finite number or a value with no JSON form
     */
    public static byte[] write(Gltf gltf) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream(1 << 16);
        try (JsonGenerator g = JSON.createGenerator(bytes, JsonEncoding.UTF8)) {
            new GltfJsonWriter(g).root(gltf);
        } catch (IOException e) {
            throw new UncheckedIOException(e); // a byte array cannot fail
        }
        return bytes.toByteArray();
    }

    /** The JSON text of one free-form value (for tests of the number and string forms). */
    static String value(Object value) {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (JsonGenerator g = JSON.createGenerator(bytes, JsonEncoding.UTF8)) {
            new GltfJsonWriter(g).any(value);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return bytes.toString(java.nio.charset.StandardCharsets.UTF_8);
    }

    private void root(Gltf g) throws IOException {
        out.writeStartObject();
        asset(g.asset());
        if (!g.extensionsUsed().isEmpty()) {
            strings("extensionsUsed", g.extensionsUsed());
        }
        if (!g.extensionsRequired().isEmpty()) {
            strings("extensionsRequired", g.extensionsRequired());
        }
        if (g.scene() >= 0) {
            out.writeNumberField("scene", g.scene());
        }
        array("scenes", g.scenes(), this::scene);
        array("nodes", g.nodes(), this::node);
        array("meshes", g.meshes(), this::mesh);
        array("materials", g.materials(), this::material);
        array("cameras", g.cameras(), this::camera);
        array("textures", g.textures(), this::texture);
        array("images", g.images(), this::image);
        array("samplers", g.samplers(), this::sampler);
        array("accessors", g.accessors(), this::accessor);
        array("bufferViews", g.bufferViews(), this::bufferView);
        array("buffers", g.buffers(), this::buffer);
        if (!g.lights().isEmpty()) {
            out.writeObjectFieldStart("extensions");
            out.writeObjectFieldStart("KHR_lights_punctual");
            array("lights", g.lights(), this::light);
            out.writeEndObject();
            out.writeEndObject();
        }
        out.writeEndObject();
    }

    @FunctionalInterface
    private interface Writer<T> {
        void write(T value) throws IOException;
    }

    /** A member holding an array of objects; nothing when the list is empty (glTF arrays may not be). */
    private <T> void array(String name, List<T> items, Writer<T> w) throws IOException {
        if (items.isEmpty()) {
            return;
        }
        out.writeArrayFieldStart(name);
        for (T t : items) {
            w.write(t);
        }
        out.writeEndArray();
    }

    private void strings(String name, List<String> values) throws IOException {
        out.writeArrayFieldStart(name);
        for (String s : values) {
            out.writeString(s);
        }
        out.writeEndArray();
    }

    private void asset(GltfAsset a) throws IOException {
        out.writeObjectFieldStart("asset");
        out.writeStringField("version", a.version());
        if (a.generator() != null) {
            out.writeStringField("generator", a.generator());
        }
        extras(a.extras());
        out.writeEndObject();
    }

    private void scene(GltfScene s) throws IOException {
        out.writeStartObject();
        name(s.name());
        if (!s.nodes().isEmpty()) {
            ints("nodes", s.nodes());
        }
        extras(s.extras());
        out.writeEndObject();
    }

    private void node(GltfNode n) throws IOException {
        out.writeStartObject();
        name(n.name());
        if (!n.children().isEmpty()) {
            ints("children", n.children());
        }
        numbers("matrix", n.matrix());
        numbers("translation", n.translation());
        numbers("rotation", n.rotation());
        numbers("scale", n.scale());
        index("mesh", n.mesh());
        index("camera", n.camera());
        if (n.light() >= 0) {
            out.writeObjectFieldStart("extensions");
            out.writeObjectFieldStart("KHR_lights_punctual");
            out.writeNumberField("light", n.light());
            out.writeEndObject();
            out.writeEndObject();
        }
        extras(n.extras());
        out.writeEndObject();
    }

    private void mesh(GltfMesh m) throws IOException {
        out.writeStartObject();
        name(m.name());
        array("primitives", m.primitives(), this::primitive);
        out.writeEndObject();
    }

    private void primitive(GltfPrimitive p) throws IOException {
        out.writeStartObject();
        out.writeObjectFieldStart("attributes");
        for (Map.Entry<String, Integer> e : p.attributes().entrySet()) {
            out.writeNumberField(e.getKey(), e.getValue());
        }
        out.writeEndObject();
        index("indices", p.indices());
        index("material", p.material());
        out.writeNumberField("mode", p.mode());
        out.writeEndObject();
    }

    private void material(GltfMaterial m) throws IOException {
        out.writeStartObject();
        name(m.name());
        out.writeObjectFieldStart("pbrMetallicRoughness");
        numbers("baseColorFactor", m.baseColorFactor());
        number("metallicFactor", m.metallicFactor());
        number("roughnessFactor", m.roughnessFactor());
        if (m.baseColorTexture() != null) {
            out.writeFieldName("baseColorTexture");
            textureRef(m.baseColorTexture());
        }
        out.writeEndObject();
        numbers("emissiveFactor", m.emissiveFactor());
        out.writeStringField("alphaMode", m.alphaMode().name());
        if (m.alphaMode() == AlphaMode.MASK) {
            number("alphaCutoff", m.alphaCutoff());
        }
        out.writeBooleanField("doubleSided", m.doubleSided());
        if (m.unlit()) {
            out.writeObjectFieldStart("extensions");
            out.writeObjectFieldStart("KHR_materials_unlit");
            out.writeEndObject();
            out.writeEndObject();
        }
        out.writeEndObject();
    }

    private void textureRef(GltfTextureRef t) throws IOException {
        out.writeStartObject();
        out.writeNumberField("index", t.index());
        if (t.texCoord() != 0) {
            out.writeNumberField("texCoord", t.texCoord());
        }
        TextureTransform tt = t.transform();
        if (tt != null) {
            out.writeObjectFieldStart("extensions");
            out.writeObjectFieldStart("KHR_texture_transform");
            out.writeFieldName("offset");
            any(new float[] {tt.offsetU(), tt.offsetV()});
            out.writeFieldName("rotation");
            any(tt.rotation());
            out.writeFieldName("scale");
            any(new float[] {tt.scaleU(), tt.scaleV()});
            out.writeEndObject();
            out.writeEndObject();
        }
        out.writeEndObject();
    }

    private void camera(GltfCamera c) throws IOException {
        out.writeStartObject();
        name(c.name());
        out.writeStringField("type", c.type());
        GltfCamera.Perspective p = c.perspective();
        if (p != null) {
            out.writeObjectFieldStart("perspective");
            if (p.aspectRatio() > 0) {
                number("aspectRatio", p.aspectRatio());
            }
            number("yfov", p.yfov());
            if (p.zfar() > 0) {
                number("zfar", p.zfar());
            }
            number("znear", p.znear());
            out.writeEndObject();
        }
        out.writeEndObject();
    }

    private void texture(GltfTexture t) throws IOException {
        out.writeStartObject();
        index("sampler", t.sampler());
        index("source", t.source());
        out.writeEndObject();
    }

    private void image(GltfImage im) throws IOException {
        out.writeStartObject();
        name(im.name());
        if (im.uri() != null) {
            out.writeStringField("uri", im.uri());
        }
        index("bufferView", im.bufferView());
        if (im.mimeType() != null) {
            out.writeStringField("mimeType", im.mimeType());
        }
        out.writeEndObject();
    }

    private void sampler(GltfSampler s) throws IOException {
        out.writeStartObject();
        code("magFilter", s.magFilter());
        code("minFilter", s.minFilter());
        code("wrapS", s.wrapS());
        code("wrapT", s.wrapT());
        out.writeEndObject();
    }

    private void accessor(GltfAccessor a) throws IOException {
        out.writeStartObject();
        index("bufferView", a.bufferView());
        if (a.byteOffset() > 0) {
            out.writeNumberField("byteOffset", a.byteOffset());
        }
        out.writeNumberField("componentType", a.componentType());
        if (a.normalized()) {
            out.writeBooleanField("normalized", true);
        }
        out.writeNumberField("count", a.count());
        out.writeStringField("type", a.type());
        numbers("min", a.min());
        numbers("max", a.max());
        out.writeEndObject();
    }

    private void bufferView(GltfBufferView v) throws IOException {
        out.writeStartObject();
        out.writeNumberField("buffer", v.buffer());
        out.writeNumberField("byteOffset", v.byteOffset());
        out.writeNumberField("byteLength", v.byteLength());
        code("byteStride", v.byteStride());
        code("target", v.target());
        out.writeEndObject();
    }

    private void buffer(GltfBuffer b) throws IOException {
        out.writeStartObject();
        if (b.uri() != null) {
            out.writeStringField("uri", b.uri());
        }
        out.writeNumberField("byteLength", b.byteLength());
        out.writeEndObject();
    }

    private void light(GltfLight l) throws IOException {
        out.writeStartObject();
        name(l.name());
        out.writeStringField("type", l.type());
        numbers("color", l.color());
        number("intensity", l.intensity());
        if (l.range() > 0 && !l.type().equals("directional")) {
            number("range", l.range());
        }
        if (l.type().equals("spot")) {
            out.writeObjectFieldStart("spot");
            number("innerConeAngle", l.innerConeAngle());
            number("outerConeAngle", l.outerConeAngle());
            out.writeEndObject();
        }
        out.writeEndObject();
    }

    // ---------------------------------------------------------------------------------------------

    private void name(String name) throws IOException {
        if (name != null) {
            out.writeStringField("name", name);
        }
    }

    private void index(String name, int index) throws IOException {
        if (index >= 0) {
            out.writeNumberField(name, index);
        }
    }

    private void code(String name, int code) throws IOException {
        if (code != 0) {
            out.writeNumberField(name, code);
        }
    }

    private void ints(String name, List<Integer> values) throws IOException {
        out.writeArrayFieldStart(name);
        for (int v : values) {
            out.writeNumber(v);
        }
        out.writeEndArray();
    }

    private void number(String name, double d) throws IOException {
        out.writeFieldName(name);
        number(d);
    }

    private void numbers(String name, double[] values) throws IOException {
        if (values != null) {
            out.writeFieldName(name);
            any(values);
        }
    }

    private void extras(Map<String, Object> extras) throws IOException {
        if (!extras.isEmpty()) {
            out.writeFieldName("extras");
            any(extras);
        }
    }

    private void number(double d) throws IOException {
        if (!Double.isFinite(d)) {
            throw new IllegalArgumentException("JSON has no form for " + d);
        }
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            out.writeNumber((long) d);
        } else {
            out.writeNumber(d);
        }
    }

    private void floatNumber(float f) throws IOException {
        if (!Float.isFinite(f)) {
            throw new IllegalArgumentException("JSON has no form for " + f);
        }
        if (f == Math.rint(f) && Math.abs(f) < 1e7f) {
            out.writeNumber((long) f);
        } else {
            // Float.toString is the shortest text that reads back as the same float.
            out.writeNumber(Float.toString(f));
        }
    }

    /** A free-form value. */
    private void any(Object value) throws IOException {
        if (value == null) {
            out.writeNull();
        } else if (value instanceof String s) {
            out.writeString(s);
        } else if (value instanceof Boolean b) {
            out.writeBoolean(b);
        } else if (value instanceof Float f) {
            floatNumber(f);
        } else if (value instanceof Double d) {
            number(d);
        } else if (value instanceof Number n) {
            out.writeNumber(n.longValue());
        } else if (value instanceof Map<?, ?> map) {
            out.writeStartObject();
            for (Map.Entry<?, ?> e : map.entrySet()) {
                out.writeFieldName(String.valueOf(e.getKey()));
                any(e.getValue());
            }
            out.writeEndObject();
        } else if (value instanceof List<?> list) {
            out.writeStartArray();
            for (Object o : list) {
                any(o);
            }
            out.writeEndArray();
        } else if (value instanceof double[] a) {
            out.writeStartArray();
            for (double d : a) {
                number(d);
            }
            out.writeEndArray();
        } else if (value instanceof float[] a) {
            out.writeStartArray();
            for (float f : a) {
                floatNumber(f);
            }
            out.writeEndArray();
        } else if (value instanceof int[] a) {
            out.writeStartArray();
            for (int i : a) {
                out.writeNumber(i);
            }
            out.writeEndArray();
        } else {
            throw new IllegalArgumentException("no JSON form for " + value.getClass().getName());
        }
    }
}
