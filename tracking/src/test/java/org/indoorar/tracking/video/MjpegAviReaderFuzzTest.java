package org.indoorar.tracking.video;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;

/**
 * Coverage-guided fuzzing of the MJPEG AVI container reader ({@link MjpegAviReader}: RIFF lists,
 * headers, the index, each frame's chunk and JPEG header; no OpenCV): every input either reads, with
 * a sane size, rate and frame count, or ends in a {@link VideoException} naming the file; never
 * another exception, a read past the end or an allocation past the stated limits.
 *
 * <p>Under plain {@code mvn verify} this replays the seeds in
 * {@code MjpegAviReaderFuzzTestInputs/container/} (a tiny AVI from the project's writer, and the
 * damaged ones the reader once got wrong or must refuse). A fuzzing run:
 * {@code JAZZER_FUZZ=1 mvn -pl tracking -am verify -Dtest=MjpegAviReaderFuzzTest
 * -Dsurefire.failIfNoSpecifiedTests=false}.
 */
class MjpegAviReaderFuzzTest {

    private static final Path NAME = Path.of("fuzz.avi");

    @FuzzTest(maxDuration = "2m")
    void container(byte[] input) {
        try (MjpegAviReader r = MjpegAviReader.read(new BytesChannel(input), NAME)) {
            assertThat(r.width()).isBetween(1, MjpegAviReader.MAX_SIDE);
            assertThat(r.height()).isBetween(1, MjpegAviReader.MAX_SIDE);
            assertThat(r.fps()).isPositive().isFinite();
            assertThat(r.frameCount()).isBetween(1, MjpegAviReader.MAX_FRAMES);
            for (int i = 0; i < Math.min(r.frameCount(), 256); i++) {
                assertThat(r.frameOffset(i) + 8).isLessThanOrEqualTo(input.length);
                try {
                    byte[] jpeg = r.frame(i);
                    assertThat(jpeg.length).isLessThanOrEqualTo(input.length);
                    if (jpeg.length > 0) {
                        assertThat(JpegHeader.read(jpeg)).isEqualTo(new JpegHeader(r.width(), r.height()));
                    }
                } catch (VideoException e) {
                    assertNamesTheFile(e);
                }
            }
        } catch (VideoException e) {
            assertNamesTheFile(e);
        }
    }

    private static void assertNamesTheFile(VideoException e) {
        assertThat(e.getMessage()).startsWith(NAME + ": ");
        assertThat(e.file()).isEqualTo(NAME);
    }
}
