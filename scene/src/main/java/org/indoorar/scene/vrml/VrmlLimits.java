package org.indoorar.scene.vrml;

/**
 * How much one conversion may read, expand and write. Past a limit the conversion stops with a
 * {@link VrmlException} that names the node (file, line, column) and the limit, so hostile or
 * broken input ends in a clear error instead of a stack overflow, an exhausted heap or an
 * endless run.
 *
 * @param maxNesting       nodes inside nodes, PROTO bodies and Inlines included
 * @param maxNodes         nodes parsed in all files, each PROTO instance's copy counted; and, apart,
 *                         node uses the conversion walks (a USE'd or inlined node counts at each use)
 * @param maxInlineFiles   distinct files read through Inline (each is read and parsed once)
 * @param maxVertices      vertices written to the .glb (a shared mesh counts once), and vertices one
 *                         Extrusion or ElevationGrid may generate
 * @param maxTexturePixels width times height of one texture (ImageTexture or PixelTexture)
 * @param maxFileBytes     size of one file read (the scene, an Inline, a texture)
 */
public record VrmlLimits(int maxNesting, long maxNodes, int maxInlineFiles, long maxVertices, long maxTexturePixels,
                         long maxFileBytes) {

    /**
     * The limits of {@code indoorar convert}: 200 deep, 1,000,000 nodes, 1,000 Inline files,
     * 10,000,000 vertices, 4096 x 4096 texture pixels, 256 MiB a file. A 1,000,000-triangle floor
     * is well inside them.
     */
    public static final VrmlLimits DEFAULT = new VrmlLimits(200, 1_000_000, 1_000, 10_000_000, 4096L * 4096,
            256L << 20);

    public VrmlLimits {
        if (maxNesting < 1 || maxNodes < 1 || maxInlineFiles < 0 || maxVertices < 1 || maxTexturePixels < 1
                || maxFileBytes < 1) {
            throw new IllegalArgumentException("limits must be positive");
        }
    }

    /** {@code n} with thousands separators, as the limits are written in messages. */
    public static String count(long n) {
        return String.format(java.util.Locale.ROOT, "%,d", n);
    }
}
