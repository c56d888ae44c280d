package org.indoorar.scene.bench;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Writes a synthetic VRML97 building floor for benchmarks: a grid of DEF-named rooms, each with
 * four walls (IndexedFaceSet boxes), a slab (Box), a duct (a bent Extrusion with a round
 * cross-section, smooth-shaded) and a pipe (Cylinder): 500 triangles per room. The floor is placed
 * at world coordinates (E 297000, H 20, N 5039000 in VRML's y-up frame) so the converter's
 * double-precision baking is exercised.
 */
public final class FloorGenerator {

    /** Triangles per room. */
    public static final int TRIANGLES_PER_ROOM = 4 * 12 + 12 + (9 * 16 * 2 + 2 * 14) + (64 + 2 * 30);

    private FloorGenerator() {
    }

    /** Rooms needed for at least {@code triangles} triangles. */
    public static int roomsFor(long triangles) {
        return (int) Math.max(1, (triangles + TRIANGLES_PER_ROOM - 1) / TRIANGLES_PER_ROOM);
    }

    /** Writes a floor of {@code rooms} rooms (6 m x 5 m each, in a square-ish grid). */
    public static void write(Path file, int rooms) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("#VRML V2.0 utf8\n# Synthetic floor: " + rooms + " rooms, " + (long) rooms * TRIANGLES_PER_ROOM
                    + " triangles\n");
            w.write("DEF WallApp Appearance { material Material { diffuseColor 0.9 0.9 0.85 } }\n");
            w.write("DEF SlabApp Appearance { material Material { diffuseColor 0.5 0.5 0.5 } }\n");
            w.write("DEF DuctApp Appearance { material Material { diffuseColor 0.7 0.7 0.75 shininess 0.8 } }\n");
            w.write("DEF PipeApp Appearance { material Material { diffuseColor 0.1 0.3 0.9 } }\n");
            w.write("DEF Floor_B1 Transform { translation 297000.25 20 -5039000.75 children [\n");
            StringBuilder sb = new StringBuilder(8192);
            int cols = (int) Math.ceil(Math.sqrt(rooms));
            for (int r = 0; r < rooms; r++) {
                sb.setLength(0);
                room(sb, r, cols);
                w.write(sb.toString());
            }
            w.write("] }\n");
        }
    }

    private static void room(StringBuilder sb, int r, int cols) {
        double x0 = (r % cols) * 6.0;
        double z0 = -(r / cols) * 5.0;
        String id = String.format(Locale.ROOT, "%05d", r);
        sb.append("DEF Room_").append(id).append(" Transform { translation ").append(num(x0)).append(" 0 ")
                .append(num(z0)).append(" children [\n");
        // walls: north, south (6 m), west, east (5 m); 0.15 m thick, 3 m high
        wall(sb, "W_" + id + "_N", 0, -5, 6, 0.15);
        wall(sb, "W_" + id + "_S", 0, -0.15, 6, 0.15);
        wall(sb, "W_" + id + "_W", 0, -5, 0.15, 5);
        wall(sb, "W_" + id + "_E", 5.85, -5, 0.15, 5);
        sb.append("DEF Slab_").append(id).append(" Transform { translation 3 -0.1 -2.5 children Shape { ")
                .append("appearance USE SlabApp geometry Box { size 6 0.2 5 } } }\n");
        sb.append("DEF Duct_").append(id).append(" Shape { appearance USE DuctApp geometry Extrusion {\n")
                .append(" creaseAngle 1.0 spine [");
        for (int i = 0; i < 10; i++) {
            sb.append(' ').append(num(0.3 + i * 0.6)).append(' ').append(num(2.7 + 0.05 * (i % 3))).append(' ')
                    .append(num(-1.2 - 0.1 * (i % 2)));
        }
        sb.append(" ]\n crossSection [");
        for (int k = 0; k <= 16; k++) {
            double a = 2 * Math.PI * (k % 16) / 16;
            sb.append(' ').append(num(0.15 * Math.cos(a))).append(' ').append(num(-0.15 * Math.sin(a)));
        }
        sb.append(" ] } }\n");
        sb.append("DEF Pipe_").append(id).append(" Transform { translation 3 2.5 -3.5 rotation 0 0 1 1.5707963 ")
                .append("children Shape { appearance USE PipeApp geometry Cylinder { radius 0.04 height 5.6 } } }\n");
        sb.append("] }\n");
    }

    /** A wall box from (x, z) with size dx by dz (z toward negative), 3 m high. */
    private static void wall(StringBuilder sb, String name, double x, double z, double dx, double dz) {
        double x1 = x + dx;
        double z1 = z + dz;
        sb.append("DEF ").append(name).append(" Shape { appearance USE WallApp geometry IndexedFaceSet { coord ")
                .append("Coordinate { point [");
        double[][] p = {{x, 0, z1}, {x1, 0, z1}, {x1, 3, z1}, {x, 3, z1}, {x, 0, z}, {x1, 0, z}, {x1, 3, z}, {x, 3, z}};
        for (double[] q : p) {
            sb.append(' ').append(num(q[0])).append(' ').append(num(q[1])).append(' ').append(num(q[2])).append(',');
        }
        sb.append(" ] }\n coordIndex [ 0 1 2 3 -1 5 4 7 6 -1 1 5 6 2 -1 4 0 3 7 -1 3 2 6 7 -1 4 5 1 0 -1 ] } }\n");
    }

    private static String num(double d) {
        if (d == Math.rint(d)) {
            return Long.toString((long) d);
        }
        String s = String.format(Locale.ROOT, "%.4f", d);
        s = s.replaceAll("0+$", "");
        return s.endsWith(".") ? s.substring(0, s.length() - 1) : s;
    }
}
