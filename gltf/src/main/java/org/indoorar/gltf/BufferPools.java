package org.indoorar.gltf;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfBufferView;
import org.indoorar.gltf.model.JsonPosition;

/**
 * The buffer views of a .glb being laid out, and the pools that vertex attributes and indices
 * share: one view per kind (3-, 2- and 4-float attributes, 16- and 32-bit indices) holding every
 * primitive's array of that kind one after the other, each accessor pointing into it by its
 * byteOffset. One view per array made the JSON a third bigger and slower to read (42,000 views
 * for 14,000 meshes). Images get a view each.
 */
final class BufferPools {

    private static final int ARRAY_BUFFER = 34962;
    private static final int ELEMENT_ARRAY_BUFFER = 34963;

    /** The kinds of pooled arrays. */
    enum Pool {
        VEC3(12, ARRAY_BUFFER), VEC2(8, ARRAY_BUFFER), VEC4(16, ARRAY_BUFFER), INDEX16(0, ELEMENT_ARRAY_BUFFER),
        INDEX32(0, ELEMENT_ARRAY_BUFFER);

        final int stride;
        final int target;

        Pool(int stride, int target) {
            this.stride = stride;
            this.target = target;
        }
    }

    /** A buffer view whose place in the BIN chunk is known only once every pool is full. */
    private static final class View {
        long byteOffset;
        long byteLength;
        int byteStride;
        int target;
    }

    private final List<View> views = new ArrayList<>();
    private final List<GltfAccessor> accessors = new ArrayList<>();
    private final List<BinParts.Part> parts = new ArrayList<>();
    private final Map<Pool, Integer> poolView = new EnumMap<>(Pool.class);
    private final Map<Pool, List<BinParts.Part>> poolParts = new EnumMap<>(Pool.class);
    private final Map<Pool, Long> poolLength = new EnumMap<>(Pool.class);
    private long offset;
    private boolean laidOut;

    /** Adds a view of its own for {@code part} (an image) at the current end of the BIN chunk; returns its index. */
    int addView(BinParts.Part part) {
        View v = new View();
        v.byteOffset = offset;
        v.byteLength = part.length();
        views.add(v);
        parts.add(part);
        offset += BinParts.padded(part.length());
        return views.size() - 1;
    }

    /**
     * Adds an accessor of {@code part}'s data to its pool's view and returns the accessor's index.
     *
     * @param minMax per-component minimum and maximum, or null
     */
    int accessor(Pool pool, BinParts.Part part, int componentType, int count, String type, float[][] minMax) {
        int view = poolView.computeIfAbsent(pool, k -> {
            views.add(new View());
            return views.size() - 1;
        });
        long at = poolLength.getOrDefault(pool, 0L);
        if (at > Integer.MAX_VALUE) {
            throw new IllegalStateException("a buffer view of more than 2 GiB");
        }
        poolParts.computeIfAbsent(pool, k -> new ArrayList<>()).add(part);
        // every part is padded to a multiple of 4 (see BinParts.writeAll), inside the view
        poolLength.put(pool, at + BinParts.padded(part.length()));
        accessors.add(new GltfAccessor(view, at, componentType, false, count, type,
                minMax == null ? null : doubles(minMax[0]), minMax == null ? null : doubles(minMax[1]), false,
                JsonPosition.NONE));
        return accessors.size() - 1;
    }

    /** Appends the pools' parts to the BIN chunk, pool after pool, and completes their views. */
    void layOut() {
        for (Map.Entry<Pool, Integer> e : poolView.entrySet()) {
            View v = views.get(e.getValue());
            v.byteOffset = offset;
            v.byteLength = poolLength.get(e.getKey());
            v.byteStride = e.getKey().stride;
            v.target = e.getKey().target;
            parts.addAll(poolParts.get(e.getKey()));
            offset += v.byteLength;
        }
        laidOut = true;
    }

    /** The buffer views, in index order (after {@link #layOut}). */
    List<GltfBufferView> views() {
        if (!laidOut) {
            throw new IllegalStateException("not laid out");
        }
        List<GltfBufferView> out = new ArrayList<>(views.size());
        for (View v : views) {
            out.add(new GltfBufferView(0, v.byteOffset, v.byteLength, v.byteStride, v.target, JsonPosition.NONE));
        }
        return out;
    }

    List<GltfAccessor> accessors() {
        return accessors;
    }

    /** The parts of the BIN chunk in file order (after {@link #layOut}). */
    List<BinParts.Part> parts() {
        return parts;
    }

    /** Length of the BIN chunk's data. */
    long length() {
        return offset;
    }

    /** A float as the double of its shortest decimal text, so the JSON shows the float's digits. */
    static double shortest(float f) {
        return Double.parseDouble(Float.toString(f));
    }

    static double[] doubles(float[] f) {
        if (f == null) {
            return null;
        }
        double[] d = new double[f.length];
        for (int i = 0; i < f.length; i++) {
            d[i] = shortest(f[i]);
        }
        return d;
    }
}
