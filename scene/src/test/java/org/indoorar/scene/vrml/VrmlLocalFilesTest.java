package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.model.GltfImage;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Inline and ImageTexture URLs are read only from the scene's folder (and its subfolders) or an
 * allowed root: an absolute path, a ../ escape, a file: URL or a symbolic link out of it is
 * refused with a warning, and nothing of the refused file reaches the .glb or a message.
 */
class VrmlLocalFilesTest {

    /** Bytes no test scene contains: if they are in a .glb or a message, a refused file was read. */
    private static final String SECRET = "SECRET-7f3a";

    @TempDir
    Path dir;

    private Path scene;
    private Path outside;
    private Path secretPng;
    private Path secretWrl;

    @BeforeEach
    void folders() throws IOException {
        scene = Files.createDirectories(dir.resolve("site/scene"));
        outside = Files.createDirectories(dir.resolve("elsewhere"));
        secretPng = outside.resolve("secret.png");
        png(secretPng, true);
        secretWrl = outside.resolve("secret.wrl");
        Files.writeString(secretWrl, SECRET + " first line\n");
    }

    /** A 2 x 2 PNG that carries the secret in a text chunk, so its bytes are recognisable. */
    private static void png(Path p, boolean secret) throws IOException {
        BufferedImage img = new BufferedImage(2, 2, BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, 0xff0000);
        ImageIO.write(img, "png", p.toFile());
        if (secret) {
            byte[] b = Files.readAllBytes(p);
            // insert a tEXt chunk before IEND (CRC not checked by the sniffing, and we refuse it anyway)
            byte[] text = ("\0\0\0\u000btEXt" + SECRET + "\0\0\0\0").getBytes(StandardCharsets.ISO_8859_1);
            byte[] out = new byte[b.length + text.length];
            System.arraycopy(b, 0, out, 0, b.length - 12);
            System.arraycopy(text, 0, out, b.length - 12, text.length);
            System.arraycopy(b, b.length - 12, out, b.length - 12 + text.length, 12);
            Files.write(p, out);
        }
    }

    private static String textured(String url) {
        return "#VRML V2.0 utf8\nDEF Poster Shape { appearance Appearance { texture ImageTexture { url \"" + url
                + "\" } }\n  geometry Box { } }\n";
    }

    private ConversionReport convert(String text, ConvertOptions options) throws IOException {
        Path in = scene.resolve("main.wrl");
        Files.writeString(in, text);
        return VrmlToGltf.convert(in, scene.resolve("main.glb"), options);
    }

    /** The media types of the images embedded in the converted .glb. */
    private List<String> images() throws IOException {
        return GlbFile.read(scene.resolve("main.glb")).gltf().images().stream().map(GltfImage::mimeType).toList();
    }

    private void assertNothingOfTheSecret(ConversionReport r) throws IOException {
        byte[] glb = Files.readAllBytes(scene.resolve("main.glb"));
        assertThat(new String(glb, StandardCharsets.ISO_8859_1)).doesNotContain(SECRET);
        assertThat(r.warnings().toString()).doesNotContain(SECRET);
    }

    @Test
    void texturesOutsideTheScenesFolderAreRefused() throws IOException {
        for (String url : List.of(secretPng.toString(), "../../elsewhere/secret.png", "file://" + secretPng,
                "file:" + secretPng, "file://localhost" + secretPng, "sub/../../../elsewhere/secret.png")) {
            ConversionReport r = convert(textured(url), ConvertOptions.defaults());
            assertThat(images()).as(url).isEmpty();
            assertNothingOfTheSecret(r);
            assertThat(r.warnings()).extracting(VrmlWarning::message).as(url)
                    .containsExactly("ImageTexture \"" + url + "\": outside the scene's folder and the allowed roots, not read");
            assertThat(r.triangles()).isEqualTo(12); // the box is still drawn, untextured
        }
    }

    @Test
    void aSymbolicLinkOutOfTheFolderIsRefused() throws IOException {
        Path link = scene.resolve("link.png");
        try {
            Files.createSymbolicLink(link, secretPng);
        } catch (UnsupportedOperationException | IOException e) {
            org.junit.jupiter.api.Assumptions.abort("no symbolic links here: " + e);
        }
        ConversionReport r = convert(textured("link.png"), ConvertOptions.defaults());
        assertThat(images()).isEmpty();
        assertNothingOfTheSecret(r);
        assertThat(r.warnings()).extracting(VrmlWarning::message)
                .contains("ImageTexture \"link.png\": outside the scene's folder and the allowed roots, not read");
    }

    @Test
    void anInlineOutsideTheFolderIsNotReadAndItsContentIsInNoMessage() throws IOException {
        for (String url : List.of(secretWrl.toString(), "../../elsewhere/secret.wrl", "file://" + secretWrl)) {
            ConversionReport r = convert("#VRML V2.0 utf8\nInline { url \"" + url + "\" }\nShape { geometry Box {} }\n",
                    ConvertOptions.defaults());
            assertNothingOfTheSecret(r);
            // one warning: the refusal (a second "none of [..] is a readable local file" said it again)
            assertThat(r.warnings()).extracting(VrmlWarning::message).as(url)
                    .containsExactly("Inline \"" + url + "\": outside the scene's folder and the allowed roots, not read");
            assertThat(r.triangles()).isEqualTo(12);
        }
    }

    @Test
    void filesInTheFolderAndItsSubfoldersAreRead() throws IOException {
        Files.createDirectories(scene.resolve("tex"));
        png(scene.resolve("tex/wall.png"), false);
        Files.writeString(scene.resolve("tex/part.wrl"), textured("wall.png")); // relative to the inlined file
        ConversionReport r = convert("#VRML V2.0 utf8\nInline { url \"tex/part.wrl\" }\n"
                + "Shape { appearance Appearance { texture ImageTexture { url \"./tex/../tex/wall.png\" } } "
                + "geometry Box {} }\n", ConvertOptions.defaults());
        assertThat(r.triangles()).isEqualTo(24);
        assertThat(images()).contains("image/png");
        assertThat(r.warnings()).extracting(VrmlWarning::message).noneMatch(m -> m.contains("not read"));
    }

    @Test
    void anAllowedRootMayBeRead() throws IOException {
        ConversionReport r = convert(textured(secretPng.toString()), ConvertOptions.defaults()
                .withAllowedRoots(List.of(outside)));
        assertThat(images()).contains("image/png");
        assertThat(r.warnings()).isEmpty();
        Files.writeString(outside.resolve("part.wrl"), "#VRML V2.0 utf8\nShape { geometry Box {} }\n");
        ConversionReport inl = convert("#VRML V2.0 utf8\nInline { url \"../../elsewhere/part.wrl\" }\n",
                ConvertOptions.defaults().withAllowedRoots(List.of(outside)));
        assertThat(inl.triangles()).isEqualTo(12);
    }

    @Test
    void remoteUrlsAreNotRead() throws IOException {
        ConversionReport r = convert("#VRML V2.0 utf8\nInline { url [ \"http://example.org/a.wrl\" \"urn:x\" ] }\n",
                ConvertOptions.defaults());
        assertThat(r.warnings()).extracting(VrmlWarning::message)
                .contains("Inline http://example.org/a.wrl: only local files are read", "Inline urn:x: only local files are read");
    }
}
