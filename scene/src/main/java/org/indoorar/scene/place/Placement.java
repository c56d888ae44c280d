package org.indoorar.scene.place;

import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Properties;

/**
 * Where a CAD model sits in the world: world = T + s R(alpha) m, with m the model point in world
 * axes (E, N, H), R a rotation about the vertical by {@code alpha} (counter-clockwise seen from
 * above, from east toward north), s a uniform scale and T a translation in metres (double).
 *
 * <p>Model axes: a y-up model (VRML, glTF) has m = (x, -z, y); a z-up model ({@code zUp}, as
 * 3D Studio Max exports) has m = (x, y, z). Model coordinates are the model's own (VRML) frame,
 * before any origin a .glb subtracted.
 *
 * <p>Immutable.
 *
 * @param alpha     rotation about the vertical, radians, counter-clockwise seen from above
 * @param scale     uniform scale (world metres per model unit)
 * @param easting   T east, metres
 * @param northing  T north, metres
 * @param height    T up, metres
 * @param zUp       true when the model's up axis is z
 */
public record Placement(double alpha, double scale, double easting, double northing, double height, boolean zUp) {

    /** The file a placement is stored in beside a model: {@code MODEL.placement}. */
    public static Path fileFor(Path model) {
        return model.resolveSibling(model.getFileName() + ".placement");
    }

    public Placement {
        if (!(scale > 0) || !Double.isFinite(scale) || !Double.isFinite(alpha) || !Double.isFinite(easting)
                || !Double.isFinite(northing) || !Double.isFinite(height)) {
            throw new IllegalArgumentException("placement needs finite values and a positive scale");
        }
    }

    /** No rotation, scale 1, no translation: the model is in world coordinates already. */
    public static Placement identity(boolean zUp) {
        return new Placement(0, 1, 0, 0, 0, zUp);
    }

    /** The model point in world axes (E, N, H), unscaled and unrotated. */
    public double[] worldAxes(double x, double y, double z) {
        return zUp ? new double[] {x, y, z} : new double[] {x, -z, y};
    }

    /** The world point (E, N, H, metres) of a model-frame point. */
    public double[] toWorld(double x, double y, double z) {
        double[] m = worldAxes(x, y, z);
        double c = Math.cos(alpha);
        double s = Math.sin(alpha);
        return new double[] {easting + scale * (c * m[0] - s * m[1]), northing + scale * (s * m[0] + c * m[1]),
            height + scale * m[2]};
    }

    /** The model-frame point of a world point (E, N, H, metres). */
    public double[] toModel(double e, double n, double h) {
        double de = (e - easting) / scale;
        double dn = (n - northing) / scale;
        double dh = (h - height) / scale;
        double c = Math.cos(alpha);
        double s = Math.sin(alpha);
        double mx = c * de + s * dn;
        double my = -s * de + c * dn;
        return zUp ? new double[] {mx, my, dh} : new double[] {mx, dh, -my};
    }

    /**
     * The placement mapping two diagonal points of the model onto their world positions: the
     * rotation and scale come from the horizontal vector A to B, the translation puts A exactly on
     * its world point; heights are scaled by the same factor.
     *
     * @param modelA first point, model frame (x, y, z)
     * @param modelB the diagonally opposite point, model frame
     * @param worldA world position of A (E, N, H)
     * @param worldB world position of B (E, N, H)
     * @param zUp    true for a z-up model
     * @throws IllegalArgumentException when A and B coincide horizontally in either frame
     */
    public static Placement fromTwoPoints(double[] modelA, double[] modelB, double[] worldA, double[] worldB,
                                          boolean zUp) {
        Placement axes = identity(zUp);
        double[] a = axes.worldAxes(modelA[0], modelA[1], modelA[2]);
        double[] b = axes.worldAxes(modelB[0], modelB[1], modelB[2]);
        double mx = b[0] - a[0];
        double my = b[1] - a[1];
        double wx = worldB[0] - worldA[0];
        double wy = worldB[1] - worldA[1];
        double lm = Math.hypot(mx, my);
        double lw = Math.hypot(wx, wy);
        if (lm < 1e-9 || lw < 1e-9) {
            throw new IllegalArgumentException("the two points must differ horizontally (model distance " + lm
                    + ", world distance " + lw + ")");
        }
        double scale = lw / lm;
        double alpha = Math.atan2(wy, wx) - Math.atan2(my, mx);
        alpha = Math.atan2(Math.sin(alpha), Math.cos(alpha));
        double c = Math.cos(alpha);
        double s = Math.sin(alpha);
        double te = worldA[0] - scale * (c * a[0] - s * a[1]);
        double tn = worldA[1] - scale * (s * a[0] + c * a[1]);
        double th = worldA[2] - scale * a[2];
        return new Placement(alpha, scale, te, tn, th, zUp);
    }

    /**
     * How far (metres) B's world height is from where the placement puts it: a check that the two
     * points and the uniform scale agree vertically.
     */
    public double heightResidual(double[] modelB, double[] worldB) {
        return toWorld(modelB[0], modelB[1], modelB[2])[2] - worldB[2];
    }

    /** Writes the placement beside the model (atomically). */
    public void save(Path model) throws IOException {
        Path file = fileFor(model).toAbsolutePath();
        Properties p = new Properties();
        p.setProperty("format", "indoorar-placement-1");
        p.setProperty("alphaRadians", Double.toString(alpha));
        p.setProperty("scale", Double.toString(scale));
        p.setProperty("easting", Double.toString(easting));
        p.setProperty("northing", Double.toString(northing));
        p.setProperty("height", Double.toString(height));
        p.setProperty("upAxis", zUp ? "z" : "y");
        org.indoorar.common.io.AtomicFiles.write(file, tmp -> {
            try (Writer w = Files.newBufferedWriter(tmp, StandardCharsets.UTF_8)) {
                p.store(w, "World placement of " + model.getFileName()
                        + ": world = T + scale * Rz(alpha) * model (metres)");
            }
        });
    }

    /**
     * Reads the placement stored beside {@code model}, or returns null when there is none.
     *
     * @throws IOException when the file exists but is not a valid placement (the message names it)
     */
    public static Placement load(Path model) throws IOException {
        Path file = fileFor(model);
        if (!Files.isRegularFile(file)) {
            return null;
        }
        Properties p = new Properties();
        try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            p.load(r);
        }
        if (!"indoorar-placement-1".equals(p.getProperty("format"))) {
            throw new IOException(file + ": not an IndoorAR placement (format indoorar-placement-1)");
        }
        try {
            String up = p.getProperty("upAxis", "y");
            if (!up.equals("y") && !up.equals("z")) {
                throw new IOException(file + ": upAxis must be y or z, not " + up);
            }
            return new Placement(num(p, "alphaRadians", file), num(p, "scale", file), num(p, "easting", file),
                    num(p, "northing", file), num(p, "height", file), up.equals("z"));
        } catch (IllegalArgumentException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
    }

    private static double num(Properties p, String key, Path file) throws IOException {
        String v = p.getProperty(key);
        if (v == null) {
            throw new IOException(file + ": missing " + key);
        }
        try {
            return Double.parseDouble(v.trim());
        } catch (NumberFormatException e) {
            throw new IOException(file + ": " + key + " is not a number: " + v);
        }
    }
}
