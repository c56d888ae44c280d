package org.indoorar.tracking.synth;

import java.io.IOException;
import java.nio.file.Path;
import java.util.function.IntConsumer;
import org.indoorar.tracking.video.TruthRecordingWriter;

/**
 * Writes a synthetic recording to files: the frames as an MJPEG AVI and the exact camera poses as
 * a pose CSV (one row per frame; {@code markers} lists the markers wholly in the frame). Both files
 * are written through temporary files and appear only when complete.
 */
public final class SynthVideoFiles {

    private SynthVideoFiles() {
    }

    /**
     * Renders and writes every frame of {@code video}.
     *
     * @param quality  JPEG quality 1..100 of the AVI
     * @param progress told the number of frames done after each frame (for a progress line)
     * @return the number of frames written
     */
    public static int write(SyntheticVideo video, Path avi, Path truthCsv, int quality, IntConsumer progress)
            throws IOException {
        int n = video.frameCount();
        try (TruthRecordingWriter out = new TruthRecordingWriter(avi, truthCsv, video.width(), video.height(),
                video.fps(), quality)) {
            for (int i = 0; i < n; i++) {
                SyntheticFrame f = video.render(i);
                out.write(f.frame().image(), f.truth());
                f.frame().release();
                progress.accept(i + 1);
            }
            out.commit();
        }
        return n;
    }
}
