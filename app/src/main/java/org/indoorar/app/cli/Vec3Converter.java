package org.indoorar.app.cli;

import org.indoorar.common.geom.Vec3;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * Parses a point or vector given as three numbers separated by commas ({@code E,N,H} or
 * {@code x,y,z}) for picocli; a wrong value becomes picocli's usage error naming the option.
 */
public final class Vec3Converter implements ITypeConverter<Vec3> {
    @Override
    public Vec3 convert(String value) {
        Vec3 v;
        try {
            v = Vec3.parse(value);
        } catch (IllegalArgumentException e) {
            throw new TypeConversionException(e.getMessage() + " (three numbers separated by commas, e.g. 1.5,0,-2)");
        }
        if (!Double.isFinite(v.x()) || !Double.isFinite(v.y()) || !Double.isFinite(v.z())) {
            throw new TypeConversionException("'" + value + "' is not three finite numbers");
        }
        return v;
    }

    /** The vector as {@code {x, y, z}}, or null for null. */
    public static double[] array(Vec3 v) {
        return v == null ? null : new double[] {v.x(), v.y(), v.z()};
    }
}
