package org.indoorar.gis.extrude;

import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Checks of a set of meshes that should close a volume: edges shared by exactly two triangles
 * with opposite directions (watertight and consistently wound), and the enclosed volume's sign
 * (positive when the triangles face outward). Vertices are matched by exact world position.
 */
public final class MeshChecks {

    private MeshChecks() {
    }

    /** What {@link #check} found. */
    public record Result(int triangles, int edges, int badEdges, double volume, double upwardArea) {
        /** Every edge is shared by exactly two triangles that run along it in opposite directions. */
        public boolean watertight() {
            return badEdges == 0 && edges > 0;
        }
    }

    private record P(double x, double y, double z) {
    }

    private record E(P a, P b) {
    }

    /**
     * Checks the meshes as one surface.
     *
     * @return the triangle and edge counts, the edges not shared properly, the signed volume
     *         (cubic metres, positive for outward faces) and the area of upward-facing triangles
     *         projected on the ground (square metres)
     */
    public static Result check(List<WorldMesh> meshes) {
        Map<E, Integer> directed = new HashMap<>();
        int triangles = 0;
        double vol = 0;
        double up = 0;
        double ox = Double.NaN;
        double oy = 0;
        double oz = 0;
        for (WorldMesh m : meshes) {
            double[] p = m.positions();
            int[] ix = m.indices();
            if (Double.isNaN(ox) && p.length > 0) {
                ox = p[0];
                oy = p[1];
                oz = p[2];
            }
            for (int t = 0; t < ix.length; t += 3) {
                P[] v = new P[3];
                for (int k = 0; k < 3; k++) {
                    int i = ix[t + k] * 3;
                    v[k] = new P(p[i], p[i + 1], p[i + 2]);
                }
                for (int k = 0; k < 3; k++) {
                    directed.merge(new E(v[k], v[(k + 1) % 3]), 1, Integer::sum);
                }
                // Volume relative to a point near the mesh: a . (b x c) / 6, in double.
                double ax = v[0].x - ox, ay = v[0].y - oy, az = v[0].z - oz;
                double bx = v[1].x - ox, by = v[1].y - oy, bz = v[1].z - oz;
                double cx = v[2].x - ox, cy = v[2].y - oy, cz = v[2].z - oz;
                vol += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6.0;
                double nz = ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) / 2.0;
                if (nz > 0) {
                    up += nz;
                }
                triangles++;
            }
        }
        int bad = 0;
        int edges = 0;
        for (Map.Entry<E, Integer> e : directed.entrySet()) {
            E k = e.getKey();
            Integer reverse = directed.get(new E(k.b(), k.a()));
            if (e.getValue() != 1 || reverse == null || reverse != 1) {
                bad++;
            }
            edges++;
        }
        return new Result(triangles, edges / 2, bad, vol, up);
    }
}
