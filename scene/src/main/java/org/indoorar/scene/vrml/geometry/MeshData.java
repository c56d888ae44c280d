package org.indoorar.scene.vrml.geometry;

/**
 * Triangles (or lines, or points) ready for glTF: float site-local positions, optional normals,
 * texture coordinates (glTF convention, v down) and RGBA colours, and indices.
 */
public record MeshData(float[] positions, float[] normals, float[] texcoords, float[] colors, int[] indices) {

    public int vertexCount() {
        return positions.length / 3;
    }
}
