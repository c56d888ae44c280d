package org.indoorar.gltf;

/**
 * What a .glb may hold before the readers refuse it as bad input. Each limit is far beyond what
 * the project's models need (the VRML converter nests at most 200 levels; the 1,000,000-triangle
 * benchmark floor has 6.6 MB of JSON) and keeps a hostile file from exhausting the stack or the
 * heap.
 */
public final class GltfLimits {

    /** Largest JSON chunk read, in bytes (256 MiB). */
    public static final int MAX_JSON_BYTES = 256 << 20;

    /** Deepest nesting of JSON objects and arrays in the JSON chunk. */
    public static final int MAX_JSON_NESTING = 128;

    /**
     * Deepest node hierarchy: a root node is at depth 1, its children at 2. jME walks its scene
     * graph recursively (update, culling, picking), so a chain of nodes is a chain of stack frames.
     */
    public static final int MAX_NODE_DEPTH = 1_000;

    private GltfLimits() {
    }
}
