package org.indoorar.scene.graph;

import com.jme3.scene.Mesh;
import com.jme3.scene.VertexBuffer.Type;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import java.nio.ShortBuffer;
import java.nio.file.Path;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfBufferView;

/**
 * Copies accessors out of a .glb's BIN chunk into jME's direct buffers: floats (checked finite),
 * normalised bytes and shorts, colours, and indices (checked against the vertex count). The
 * document has been checked, so every accessor lies inside its view and every view inside the
 * BIN chunk; what is left to check is the data itself, and each problem names the byte of the
 * file where it is.
 */
final class GlbBuffers {

    private final Path file;
    private final Gltf g;
    private final ByteBuffer bin;
    private final long binOffset;

    /**
     * @param bin       the BIN chunk's data (little-endian)
     * @param binOffset where it starts in the file (for messages)
     */
    GlbBuffers(Path file, Gltf gltf, ByteBuffer bin, long binOffset) {
        this.file = file;
        this.g = gltf;
        this.bin = bin;
        this.binOffset = binOffset;
    }

    /** Where an accessor's elements lie in the BIN chunk: offset of the first, stride, count. */
    private record Span(int offset, int stride, int count) {
    }

    private GltfException error(long binAt, String what) {
        return GltfException.atByte(file, binOffset + binAt, what);
    }

    /** A problem of an accessor's description (its type, its component type), at the accessor. */
    private GltfException accessorError(int accessor, String what) {
        GltfAccessor a = g.accessors().get(accessor);
        return GltfException.inJson(file, a.at().line(), a.at().column(), what + " (accessors[" + accessor + "])");
    }

    private Span span(int accessor, String type, int elementBytes, String what) {
        GltfAccessor a = g.accessors().get(accessor);
        if (type != null && !type.equals(a.type())) {
            throw accessorError(accessor, what + ": type " + a.type() + ", expected " + type);
        }
        GltfBufferView v = g.bufferViews().get(a.bufferView());
        if (g.buffers().get(v.buffer()).uri() != null) {
            throw new IllegalStateException("accessors[" + accessor + "] is outside the .glb (checked before)");
        }
        int stride = v.byteStride() != 0 ? v.byteStride() : elementBytes;
        long offset = v.byteOffset() + a.byteOffset();
        long end = a.count() == 0 ? offset : offset + (long) (a.count() - 1) * stride + elementBytes;
        if (end > bin.capacity() || end > v.byteOffset() + v.byteLength()) {
            // GltfChecks has checked the view against the buffer and the element size of the accessor's own
            // type; this is a read of another size (not expected to happen)
            throw error(offset, what + " (accessors[" + accessor + "]): its " + a.count() + " elements run past "
                    + "bufferViews[" + a.bufferView() + "]");
        }
        return new Span((int) offset, stride, a.count());
    }

    /** An accessor of {@code comps} floats per element (or, for texture coordinates, normalised integers). */
    FloatBuffer floats(int accessor, String type, int comps, String what) {
        GltfAccessor a = g.accessors().get(accessor);
        int ct = a.componentType();
        if (ct != GltfAccessor.FLOAT) {
            if (comps == 2 && (ct == GltfAccessor.UNSIGNED_BYTE || ct == GltfAccessor.UNSIGNED_SHORT) && a.normalized()) {
                return normalized(span(accessor, type, comps * (ct == GltfAccessor.UNSIGNED_BYTE ? 1 : 2), what), ct,
                        comps, comps);
            }
            throw accessorError(accessor, what + ": component type " + ct + ", expected FLOAT");
        }
        Span s = span(accessor, type, 4 * comps, what);
        FloatBuffer out = BufferUtils.createFloatBuffer(s.count() * comps);
        if (s.stride() == 4 * comps && ByteOrder.nativeOrder() == ByteOrder.LITTLE_ENDIAN) {
            ByteBuffer src = bin.duplicate().order(ByteOrder.LITTLE_ENDIAN);
            src.position(s.offset()).limit(s.offset() + s.count() * 4 * comps);
            out.put(src.asFloatBuffer());
        } else {
            for (int i = 0; i < s.count(); i++) {
                int at = s.offset() + i * s.stride();
                for (int c = 0; c < comps; c++) {
                    out.put(bin.getFloat(at + 4 * c));
                }
            }
        }
        out.flip();
        for (int i = 0; i < out.limit(); i++) {
            if (!Float.isFinite(out.get(i))) {
                long at = s.offset() + (long) (i / comps) * s.stride() + 4L * (i % comps);
                throw error(at, what + " (accessors[" + accessor + "]): value " + i + " is " + out.get(i));
            }
        }
        return out;
    }

    /** Normalised unsigned bytes or shorts as floats in [0, 1], padded to {@code outComps} with 1. */
    private FloatBuffer normalized(Span s, int componentType, int comps, int outComps) {
        FloatBuffer out = BufferUtils.createFloatBuffer(s.count() * outComps);
        boolean bytes = componentType == GltfAccessor.UNSIGNED_BYTE;
        for (int i = 0; i < s.count(); i++) {
            int at = s.offset() + i * s.stride();
            for (int c = 0; c < comps; c++) {
                out.put(bytes ? (bin.get(at + c) & 0xFF) / 255f : (bin.getShort(at + 2 * c) & 0xFFFF) / 65535f);
            }
            for (int c = comps; c < outComps; c++) {
                out.put(1f);
            }
        }
        return out.flip();
    }

    /** COLOR_0 (VEC3 or VEC4; float, or normalised unsigned byte or short) as RGBA floats. */
    FloatBuffer colors(int accessor, String what) {
        GltfAccessor a = g.accessors().get(accessor);
        int comps = "VEC3".equals(a.type()) ? 3 : "VEC4".equals(a.type()) ? 4 : -1;
        if (comps < 0) {
            throw accessorError(accessor, what + ": type " + a.type() + ", expected VEC3 or VEC4");
        }
        int ct = a.componentType();
        if (ct == GltfAccessor.UNSIGNED_BYTE || ct == GltfAccessor.UNSIGNED_SHORT) {
            return normalized(span(accessor, null, comps * (ct == GltfAccessor.UNSIGNED_BYTE ? 1 : 2), what), ct, comps,
                    4);
        }
        if (ct != GltfAccessor.FLOAT) {
            throw accessorError(accessor, what + ": component type " + ct);
        }
        if (comps == 4) {
            return floats(accessor, "VEC4", 4, what);
        }
        FloatBuffer rgb = floats(accessor, "VEC3", 3, what);
        FloatBuffer out = BufferUtils.createFloatBuffer(rgb.limit() / 3 * 4);
        for (int i = 0; i < rgb.limit(); i += 3) {
            out.put(rgb.get(i)).put(rgb.get(i + 1)).put(rgb.get(i + 2)).put(1f);
        }
        return out.flip();
    }

    /** Sets the mesh's index buffer from an accessor, checking every index names a vertex. */
    void setIndices(Mesh m, int accessor, int vertices, String what) {
        GltfAccessor a = g.accessors().get(accessor);
        int ct = a.componentType();
        int size = switch (ct) {
            case GltfAccessor.UNSIGNED_BYTE -> 1;
            case GltfAccessor.UNSIGNED_SHORT -> 2;
            case GltfAccessor.UNSIGNED_INT -> 4;
            default -> throw accessorError(accessor, what + ": component type " + ct
                    + ", expected an unsigned byte, short or int");
        };
        Span s = span(accessor, "SCALAR", size, what);
        if (size == 4) {
            IntBuffer out = BufferUtils.createIntBuffer(s.count());
            for (int i = 0; i < s.count(); i++) {
                int v = bin.getInt(s.offset() + i * s.stride());
                if (Integer.toUnsignedLong(v) >= vertices) {
                    throw badIndex(s, i, Integer.toUnsignedLong(v), vertices, accessor, what);
                }
                out.put(v);
            }
            m.setBuffer(Type.Index, 1, out.flip());
        } else {
            ShortBuffer out = BufferUtils.createShortBuffer(s.count());
            for (int i = 0; i < s.count(); i++) {
                int at = s.offset() + i * s.stride();
                int v = size == 1 ? bin.get(at) & 0xFF : bin.getShort(at) & 0xFFFF;
                if (v >= vertices) {
                    throw badIndex(s, i, v, vertices, accessor, what);
                }
                out.put((short) v);
            }
            m.setBuffer(Type.Index, 1, out.flip());
        }
    }

    private GltfException badIndex(Span s, int i, long v, int vertices, int accessor, String what) {
        return error(s.offset() + (long) i * s.stride(), what + " (accessors[" + accessor + "]): index " + v + " for "
                + vertices + " vertices");
    }

    /** The bytes of a buffer view (an embedded image). */
    byte[] bytes(int view) {
        GltfBufferView v = g.bufferViews().get(view);
        byte[] out = new byte[(int) v.byteLength()];
        bin.get((int) v.byteOffset(), out);
        return out;
    }

    /** Where a buffer view starts in the file (for messages). */
    long fileOffset(int view) {
        return binOffset + g.bufferViews().get(view).byteOffset();
    }
}
