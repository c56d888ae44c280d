package org.indoorar.scene.bench;

/**
 * Figures of one {@link SceneBench} run. Times are wall-clock on the machine that ran it.
 *
 * @param rooms          rooms in the generated floor
 * @param triangles      triangles converted
 * @param vrmlBytes      size of the generated VRML file
 * @param glbBytes       size of the written .glb
 * @param convertSeconds parse + convert + write
 * @param loadSeconds    loading the .glb with {@link org.indoorar.scene.graph.GlbLoader}
 * @param loader         which reader loaded it ({@link org.indoorar.scene.graph.LoadedModel#reader()})
 * @param jmeLoadSeconds loading the same file with jME's own glTF loader, for comparison (NaN when skipped)
 * @param picks          random picks timed
 * @param pickHits       picks that hit an element
 * @param firstPickMs    the first pick with the picker's set-up (jME builds collision trees lazily)
 * @param pickMedianMs   median of the timed picks
 * @param pickP95Ms      95th percentile of the timed picks
 * @param nodeCollideMedianMs median of up to 100 of the same rays through jME's {@code Node.collideWith}
 * @param renderWidth    offscreen width, pixels
 * @param renderHeight   offscreen height, pixels
 * @param framesPerSecond offscreen frames per second, or NaN when not rendered
 * @param renderer       the OpenGL renderer string, or why rendering was skipped
 * @param heapPeakBytes  peak heap in use during the run (sum of the heap pools' peaks)
 * @param heapAfterLoadBytes heap in use after loading (after a GC)
 */
public record SceneBenchResult(int rooms, long triangles, long vrmlBytes, long glbBytes, double convertSeconds,
                               double loadSeconds, String loader, double jmeLoadSeconds, int picks, int pickHits, double firstPickMs, double pickMedianMs,
                               double pickP95Ms, double nodeCollideMedianMs, int renderWidth, int renderHeight, double framesPerSecond,
                               String renderer, long heapPeakBytes, long heapAfterLoadBytes) {

    /** Triangles converted per second. */
    public double trianglesPerSecond() {
        return triangles / convertSeconds;
    }
}
