package org.indoorar.common.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.indoorar.common.io.OutputPaths.named;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class OutputPathsTest {

    @TempDir
    Path dir;

    @Test
    void theSamePathIsRefusedWithBothNames() throws Exception {
        Path a = Files.writeString(dir.resolve("a.wrl"), "#VRML V2.0 utf8\n");
        assertThatThrownBy(() -> OutputPaths.refuseOverwritingInputs(a, a))
                .isInstanceOf(InputException.class)
                .hasMessage(a + ": the output is the same file as the input: writing it would destroy the input; "
                        + "choose another output");
        assertThatThrownBy(() -> OutputPaths.refuseOverwritingInputs(List.of(named("IN", a)),
                List.of(named("--out", dir.resolve("sub/../a.wrl")))))
                .isInstanceOf(InputException.class)
                .hasMessageContaining("the output --out is the same file as the input IN (" + a + ")");
    }

    @Test
    void linksAndOtherSpellingsOfTheInputAreRefused() throws Exception {
        Path a = Files.writeString(dir.resolve("model.glb"), "x");
        Path sym = Files.createSymbolicLink(dir.resolve("link.glb"), a.getFileName());
        Path hard = Files.createLink(dir.resolve("hard.glb"), a);
        Path relative = Path.of("").toAbsolutePath().relativize(a);
        for (Path out : List.of(sym, hard, relative, dir.resolve(".").resolve("model.glb"))) {
            assertThat(OutputPaths.sameFile(a, out)).as(out.toString()).isTrue();
            assertThatThrownBy(() -> OutputPaths.refuseOverwritingInputs(a, out)).isInstanceOf(InputException.class);
        }
    }

    @Test
    void aNewOutputIsComparedByItsRealPath() throws Exception {
        Path real = Files.createDirectory(dir.resolve("real"));
        Path linkDir = Files.createSymbolicLink(dir.resolve("via"), real);
        // neither exists yet: the folder's link is resolved, the rest normalized
        assertThat(OutputPaths.sameFile(real.resolve("x/../out.csv"), linkDir.resolve("out.csv"))).isTrue();
        assertThat(OutputPaths.sameFile(real.resolve("out.csv"), real.resolve("out2.csv"))).isFalse();
    }

    @Test
    void twoOutputsThatAreOneFileAreRefused() {
        Path v = dir.resolve("walk.avi");
        assertThatThrownBy(() -> OutputPaths.refuseOverwritingInputs(List.of(),
                List.of(named("--out", v), named("--truth", dir.resolve("walk.avi")))))
                .isInstanceOf(InputException.class)
                .hasMessageContaining("the output --truth is the same file as the output --out: one would overwrite the other");
    }

    @Test
    void otherFilesAndOptionsNotGivenPass() throws Exception {
        Path in = Files.writeString(dir.resolve("in.xml"), "x");
        assertThatCode(() -> OutputPaths.refuseOverwritingInputs(
                Arrays.asList(named("IN", in), named("--id-map", null)),
                Arrays.asList(named("--out", dir.resolve("out.xml")), named("--camera-out", null))))
                .doesNotThrowAnyException();
        assertThatCode(() -> OutputPaths.refuseOverwritingInputs(in, dir.resolve("in.xml.bak")))
                .doesNotThrowAnyException();
    }

    @Test
    void anOutputThatCannotBeWrittenIsRefusedBeforeTheWork() throws Exception {
        Path in = Files.writeString(dir.resolve("in.wrl"), "x");
        Path folder = Files.createDirectory(dir.resolve("out.glb"));
        assertThatThrownBy(() -> OutputPaths.refuseOverwritingInputs(in, folder))
                .isInstanceOf(InputException.class)
                .hasMessageStartingWith(folder + ": is a folder, not a regular file");
    }
}
