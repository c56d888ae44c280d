package org.indoorar.scene.vrml;

/**
 * Triangles (or lines, or points) ready for glTF: float site-local positions, optional normals,
 * texture coordinates (glTF convention, v down) and RGBA colours, and indices.
 */
record MeshData(float[] positions, float[] normals, float[] texcoords, float[] colors, int[] indices) {

    int vertexCount() {
        return positions.length / 3;
    }
}
