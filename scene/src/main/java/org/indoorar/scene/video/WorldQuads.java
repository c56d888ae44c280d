package org.indoorar.scene.video;

import com.jme3.material.Material;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.VertexBuffer;
import com.jme3.util.BufferUtils;
import com.jme3.math.Vector3f;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.JmeSiteFrame;

/**
 * Flat rectangles given by world corners (E, N, H metres, double): each corner goes through the
 * site frame (origin subtracted in double, then rounded to float), with texture coordinates in
 * repeats of the texture and the normal of the face.
 */
final class WorldQuads {

    private WorldQuads() {
    }

    /**
     * A rectangle from its bottom-left corner {@code a}, along {@code right} and {@code up} (world
     * vectors, metres), facing right x up. The texture repeats every {@code uMetres} along right and
     * {@code vMetres} along up; {@code u0, v0} offset it (in repeats).
     */
    static Geometry quad(String name, JmeSiteFrame site, Vec3 a, Vec3 right, Vec3 up, double uMetres, double vMetres,
                         double u0, double v0, Material m) {
        Vec3 b = a.plus(right);
        Vec3 c = b.plus(up);
        Vec3 d = a.plus(up);
        Vector3f n = JmeSiteFrame.worldDirectionToJme(right.cross(up)).normalizeLocal();
        Vector3f[] p = {site.worldToJme(a), site.worldToJme(b), site.worldToJme(c), site.worldToJme(d)};
        double us = right.length() / uMetres;
        double vs = up.length() / vMetres;
        float[] uv = {(float) u0, (float) v0, (float) (u0 + us), (float) v0, (float) (u0 + us), (float) (v0 + vs),
            (float) u0, (float) (v0 + vs)};
        Mesh mesh = new Mesh();
        mesh.setBuffer(VertexBuffer.Type.Position, 3, BufferUtils.createFloatBuffer(p));
        mesh.setBuffer(VertexBuffer.Type.Normal, 3, BufferUtils.createFloatBuffer(n, n, n, n));
        mesh.setBuffer(VertexBuffer.Type.TexCoord, 2, BufferUtils.createFloatBuffer(uv));
        mesh.setBuffer(VertexBuffer.Type.Index, 3, BufferUtils.createShortBuffer(new short[] {0, 1, 2, 0, 2, 3}));
        mesh.updateBound();
        Geometry g = new Geometry(name, mesh);
        g.setMaterial(m);
        return g;
    }

    /** {@link #quad} with the texture stretched once over the rectangle. */
    static Geometry quad(String name, JmeSiteFrame site, Vec3 a, Vec3 right, Vec3 up, Material m) {
        return quad(name, site, a, right, up, right.length(), up.length(), 0, 0, m);
    }
}
