package org.indoorar.gltf;

import java.util.Objects;

/**
 * One draw of a mesh: vertex attributes, optional indices and a material. Positions are
 * <b>site-local</b> float coordinates in metres (never world coordinates: subtract an origin and
 * give it to {@link GltfBuilder#origin}); glTF is y-up and right-handed.
 *
 * <p>The arrays are not copied (they may be large): do not modify them after building.
 *
 * @param mode      points, lines or triangles
 * @param positions x, y, z per vertex (length divisible by 3)
 * @param normals   unit normals, x, y, z per vertex, or null
 * @param texcoords u, v per vertex (glTF convention: v = 0 at the image's top), or null
 * @param colors    linear RGBA per vertex, or null
 * @param indices   vertex indices (triangles counter-clockwise seen from the front), or null for
 *                  non-indexed drawing
 * @param material  index returned by {@link GltfBuilder#addMaterial}, or -1 for glTF's default
 */
public record Primitive(PrimitiveMode mode, float[] positions, float[] normals, float[] texcoords,
                        float[] colors, int[] indices, int material) {

    public Primitive {
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(positions, "positions");
        if (positions.length % 3 != 0 || positions.length == 0) {
            throw new IllegalArgumentException("positions: need a positive multiple of 3 floats, got "
                    + positions.length);
        }
        int n = positions.length / 3;
        check("normals", normals, n * 3);
        check("texcoords", texcoords, n * 2);
        check("colors", colors, n * 4);
        int count = indices != null ? indices.length : n;
        if (count % mode.verticesPerElement() != 0) {
            throw new IllegalArgumentException(mode + ": " + count + " vertices is not a multiple of "
                    + mode.verticesPerElement());
        }
        if (indices != null) {
            for (int i : indices) {
                if (i < 0 || i >= n) {
                    throw new IllegalArgumentException("index " + i + " out of range 0.." + (n - 1));
                }
            }
        }
        for (float f : positions) {
            if (!Float.isFinite(f)) {
                throw new IllegalArgumentException("positions: non-finite value " + f);
            }
        }
    }

    private static void check(String what, float[] a, int expected) {
        if (a != null && a.length != expected) {
            throw new IllegalArgumentException(what + ": expected " + expected + " floats, got " + a.length);
        }
    }

    /** An indexed triangle primitive with normals. */
    public static Primitive triangles(float[] positions, float[] normals, int[] indices, int material) {
        return new Primitive(PrimitiveMode.TRIANGLES, positions, normals, null, null, indices, material);
    }

    /** Number of vertices. */
    public int vertexCount() {
        return positions.length / 3;
    }

    /** Number of points, lines or triangles drawn. */
    public int elementCount() {
        return (indices != null ? indices.length : vertexCount()) / mode.verticesPerElement();
    }
}
