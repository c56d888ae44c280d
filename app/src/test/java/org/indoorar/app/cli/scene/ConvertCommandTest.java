package org.indoorar.app.cli.scene;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code indoorar convert}: the folders it may read, and hostile scenes ending in exit 2 with the place. */
class ConvertCommandTest {

    @TempDir
    Path dir;

    @Test
    void anInlineOutsideTheScenesFolderIsRefusedUnlessItsRootIsAllowed() throws Exception {
        Path scene = Files.createDirectories(dir.resolve("scene"));
        Path other = Files.createDirectories(dir.resolve("other"));
        Path secret = other.resolve("notes.wrl");
        Files.writeString(secret, "root:x:0:0 private first line\n");
        Path wrl = scene.resolve("room.wrl");
        Files.writeString(wrl, "#VRML V2.0 utf8\nInline { url \"" + secret + "\" }\nShape { geometry Box {} }\n");
        Path glb = scene.resolve("room.glb");

        CliRun r = CliRun.of("convert", wrl.toString(), glb.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).contains("warning: " + wrl + ":2:1: Inline \"" + secret
                + "\": outside the scene's folder and the allowed roots, not read");
        assertThat(r.out() + r.err()).doesNotContain("private first line");
        assertThat(new String(Files.readAllBytes(glb), StandardCharsets.ISO_8859_1)).doesNotContain("private");

        // allowed, it is read: and it is no VRML file
        CliRun allowed = CliRun.of("convert", wrl.toString(), glb.toString(), "--allow-root", other.toString());
        assertThat(allowed.exitCode()).isEqualTo(2);
        assertThat(allowed.err()).contains(secret + ":1:1: the first line must be the VRML97 header");

        CliRun noFolder = CliRun.of("convert", wrl.toString(), glb.toString(), "--allow-root",
                dir.resolve("none").toString());
        assertThat(noFolder.exitCode()).isEqualTo(2);
        assertThat(noFolder.err().trim()).isEqualTo("indoorar convert: --allow-root " + dir.resolve("none")
                + ": not a folder");
        assertThat(CliRun.of("convert", "--help").out()).contains("--allow-root=DIR");
    }

    @Test
    void tenThousandNestedTransformsExitTwoWithThePlace() throws Exception {
        Path wrl = dir.resolve("deep.wrl");
        Files.writeString(wrl, "#VRML V2.0 utf8\n" + "Transform { children [\n".repeat(10_000) + "] }".repeat(10_000)
                + "\n");
        CliRun r = CliRun.of("convert", wrl.toString(), dir.resolve("deep.glb").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err().trim()).isEqualTo("indoorar convert: " + wrl + ":202:1: nodes nested more than 200 deep, "
                + "the limit");
    }
}
