package org.indoorar.scene.vrml;

import java.util.List;

/**
 * What a conversion wrote.
 *
 * @param triangles  triangles written
 * @param segments   line segments written
 * @param points     points written
 * @param shapes     Shape nodes converted (each USE counts)
 * @param namedNodes glTF nodes that carry a DEF name (element ids)
 * @param origin     the model-frame origin subtracted from coordinates (x, y, z, metres)
 * @param warnings   what was read but not converted
 * @param texts      Text geometries kept as text (node extras the IndoorAR reader draws)
 */
public record ConversionReport(long triangles, long segments, long points, int shapes, List<String> namedNodes,
                               double[] origin, List<VrmlWarning> warnings, int texts) {
}
