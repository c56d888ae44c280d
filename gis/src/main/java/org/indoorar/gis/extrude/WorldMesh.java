package org.indoorar.gis.extrude;

import org.indoorar.common.geom.SiteFrame;
import java.util.Objects;

/**
 * A triangle mesh in world coordinates: the plain data the scene module turns into jME geometry
 * and {@link CampusGlb} into glTF.
 *
 * <p>Frame: world, the site CRS (x = easting, y = northing, z = height, metres), positions in
 * double precision. Triangles are counter-clockwise seen from outside (the side the normals point
 * to). Texture coordinates are in metres: on walls u runs along the facade from the ring's first
 * vertex and v up from the base level; on roofs, floors and ground polygons u, v are easting and
 * northing from the mesh's south-west corner. A material repeats its texture per metre, or scales.
 *
 * <p>The arrays are not copied (they can be large): do not modify them once the mesh is made.
 *
 * @param name the mesh's name (the building id and the part)
 * @param positions x, y, z per vertex, world, metres
 * @param normals unit normals, x, y, z per vertex, world axes
 * @param uvs u, v per vertex, metres
 * @param indices three vertex indices per triangle
 */
public record WorldMesh(String name, double[] positions, float[] normals, float[] uvs, int[] indices) {

    public WorldMesh {
        Objects.requireNonNull(name, "name");
        int n = positions.length / 3;
        if (positions.length % 3 != 0 || normals.length != n * 3 || uvs.length != n * 2 || indices.length % 3 != 0) {
            throw new IllegalArgumentException(name + ": inconsistent mesh arrays (positions " + positions.length
                    + ", normals " + normals.length + ", uvs " + uvs.length + ", indices " + indices.length + ")");
        }
    }

    public int vertexCount() {
        return positions.length / 3;
    }

    public int triangleCount() {
        return indices.length / 3;
    }

    public boolean isEmpty() {
        return indices.length == 0;
    }

    /**
     * Positions in glTF's (and jME's) y-up site frame, as floats: x = E - E0, y = z - H0,
     * z = -(N - N0). The subtraction is done in double before the cast, so a site origin near
     * the data keeps millimetres.
     */
    public float[] siteLocalPositions(SiteFrame site) {
        float[] out = new float[positions.length];
        double[] yUp = new double[3];
        for (int i = 0; i < positions.length; i += 3) {
            site.worldToYUp(positions[i], positions[i + 1], positions[i + 2], yUp, 0);
            out[i] = (float) yUp[0];
            out[i + 1] = (float) yUp[1];
            out[i + 2] = (float) yUp[2];
        }
        return out;
    }

    /** Normals in the y-up site frame: (nx, nz, -ny). */
    public float[] siteLocalNormals() {
        float[] out = new float[normals.length];
        for (int i = 0; i < normals.length; i += 3) {
            out[i] = normals[i];
            out[i + 1] = normals[i + 2];
            out[i + 2] = -normals[i + 1];
        }
        return out;
    }
}
