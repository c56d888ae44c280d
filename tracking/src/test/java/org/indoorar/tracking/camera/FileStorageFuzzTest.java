package org.indoorar.tracking.camera;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;
import org.indoorar.common.error.InputException;

/**
 * Coverage-guided fuzzing of the camera intrinsics readers (FileStorage YAML and XML): every input
 * ends in intrinsics or an {@link InputException}, never in another exception or a hang.
 *
 * <p>Under {@code mvn verify} each target replays its seeds (FileStorageFuzzTestInputs/yaml and /xml:
 * intrinsics files modelled on OpenCV's samples, and the hostile cases fixed before). A fuzzing run:
 * {@code JAZZER_FUZZ=1 mvn -B -o verify -pl tracking -am -Dsurefire.failIfNoSpecifiedTests=false
 * -Dtest=FileStorageFuzzTest}; it stops after {@code maxDuration} per target, and a crash it finds is
 * written beside the seeds, to be kept as one once fixed.
 */
class FileStorageFuzzTest {

    @FuzzTest(maxDuration = "2m")
    void yaml(byte[] input) {
        readsOrRefuses(input, IntrinsicsFiles.Format.YAML, "fuzz.yml");
    }

    @FuzzTest(maxDuration = "2m")
    void xml(byte[] input) {
        readsOrRefuses(input, IntrinsicsFiles.Format.XML, "fuzz.xml");
    }

    private static void readsOrRefuses(byte[] input, IntrinsicsFiles.Format format, String name) {
        try {
            // a default size, so that files without one get as far as their matrices
            CameraIntrinsics k = IntrinsicsFiles.parse(Path.of(name), input, format, 640, 480);
            if (!(k.fx() > 0) || !Double.isFinite(k.cx()) || k.width() <= 0) {
                throw new AssertionError("read intrinsics that are not valid: " + k);
            }
            for (double d : k.distortion()) {
                if (!(Math.abs(d) <= IntrinsicsFiles.MAX_DISTORTION)) {
                    throw new AssertionError("read a distortion coefficient past the limit: " + k);
                }
            }
        } catch (InputException expected) {
            if (!expected.getMessage().startsWith(name + ":")) {
                throw new AssertionError("an input error that does not name the file: " + expected.getMessage());
            }
        }
    }
}
