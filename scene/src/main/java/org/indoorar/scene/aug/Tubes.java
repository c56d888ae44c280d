package org.indoorar.scene.aug;

import com.jme3.math.Vector3f;
import com.jme3.scene.Mesh;
import com.jme3.scene.VertexBuffer;
import com.jme3.util.BufferUtils;
import java.util.List;

/**
 * Thick lines as real geometry (GL line widths above 1 are not portable): each segment of a
 * polyline becomes a square-section prism of the given width with its own flat normals, and each
 * joint gets an end cap so turns look closed. Coordinates in jME site metres.
 */
public final class Tubes {

    private Tubes() {
    }

    /**
     * A mesh of square prisms along a polyline.
     *
     * @param points at least two points, jME site coordinates
     * @param width  side of the square section, metres
     */
    public static Mesh polyline(List<Vector3f> points, float width) {
        if (points.size() < 2) {
            throw new IllegalArgumentException("a line needs at least two points, got " + points.size());
        }
        if (!(width > 0)) {
            throw new IllegalArgumentException("width must be > 0: " + width);
        }
        int segs = points.size() - 1;
        // per segment: 4 sides + 2 caps, 4 vertices each
        float[] pos = new float[segs * 6 * 4 * 3];
        float[] nrm = new float[pos.length];
        int[] idx = new int[segs * 6 * 6];
        int v = 0;
        int k = 0;
        float h = width / 2;
        for (int s = 0; s < segs; s++) {
            Vector3f a = points.get(s);
            Vector3f b = points.get(s + 1);
            Vector3f d = b.subtract(a);
            if (d.lengthSquared() < 1e-12f) {
                d.set(1e-6f, 0, 0);
            }
            d.normalizeLocal();
            Vector3f u = Math.abs(d.y) < 0.9f ? Vector3f.UNIT_Y.cross(d).normalizeLocal() : Vector3f.UNIT_X.cross(d).normalizeLocal();
            Vector3f w = d.cross(u).normalizeLocal();
            Vector3f[] side = {u, w, u.negate(), w.negate()};
            for (int f = 0; f < 4; f++) {
                Vector3f n = side[f];
                Vector3f t = side[(f + 1) % 4];
                Vector3f[] q = {
                    a.add(n.mult(h)).addLocal(t.mult(-h)), a.add(n.mult(h)).addLocal(t.mult(h)),
                    b.add(n.mult(h)).addLocal(t.mult(h)), b.add(n.mult(h)).addLocal(t.mult(-h))};
                v = quad(pos, nrm, idx, v, k, q, n);
                k += 6;
            }
            Vector3f[] capA = {corner(a, u, w, -h, -h), corner(a, u, w, -h, h), corner(a, u, w, h, h), corner(a, u, w, h, -h)};
            v = quad(pos, nrm, idx, v, k, capA, d.negate());
            k += 6;
            Vector3f[] capB = {corner(b, u, w, -h, -h), corner(b, u, w, h, -h), corner(b, u, w, h, h), corner(b, u, w, -h, h)};
            v = quad(pos, nrm, idx, v, k, capB, d);
            k += 6;
        }
        Mesh m = new Mesh();
        m.setBuffer(VertexBuffer.Type.Position, 3, BufferUtils.createFloatBuffer(pos));
        m.setBuffer(VertexBuffer.Type.Normal, 3, BufferUtils.createFloatBuffer(nrm));
        m.setBuffer(VertexBuffer.Type.Index, 3, BufferUtils.createIntBuffer(idx));
        m.updateBound();
        m.updateCounts();
        return m;
    }

    private static Vector3f corner(Vector3f p, Vector3f u, Vector3f w, float a, float b) {
        return p.add(u.mult(a)).addLocal(w.mult(b));
    }

    /** Writes a quad (4 vertices, 2 triangles) wound so that its front faces along {@code n}. */
    private static int quad(float[] pos, float[] nrm, int[] idx, int v, int k, Vector3f[] q, Vector3f n) {
        Vector3f cross = q[1].subtract(q[0]).crossLocal(q[2].subtract(q[0]));
        boolean flip = cross.dot(n) < 0;
        for (int i = 0; i < 4; i++) {
            Vector3f p = q[i];
            pos[(v + i) * 3] = p.x;
            pos[(v + i) * 3 + 1] = p.y;
            pos[(v + i) * 3 + 2] = p.z;
            nrm[(v + i) * 3] = n.x;
            nrm[(v + i) * 3 + 1] = n.y;
            nrm[(v + i) * 3 + 2] = n.z;
        }
        int[] order = flip ? new int[] {0, 2, 1, 0, 3, 2} : new int[] {0, 1, 2, 0, 2, 3};
        for (int i = 0; i < 6; i++) {
            idx[k + i] = v + order[i];
        }
        return v + 4;
    }
}
