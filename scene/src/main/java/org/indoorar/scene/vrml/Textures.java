package org.indoorar.scene.vrml;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import javax.imageio.ImageIO;
import org.indoorar.gltf.Texture;
import org.indoorar.scene.vrml.parse.VrmlNode;

/**
 * The texture of an Appearance, embedded in the .glb: an ImageTexture's first readable local file
 * (PNG and JPEG as they are, GIF and other formats re-encoded as PNG), or a PixelTexture's pixels
 * as PNG. Each texture node is read once.
 */
final class Textures {

    private final Warnings warnings;
    private final Map<VrmlNode, Texture> textures = new HashMap<>();

    Textures(Warnings warnings) {
        this.warnings = warnings;
    }

    /** The texture of {@code app}, or null when it has none or it cannot be read (a warning says why). */
    Texture texture(VrmlNode app) throws IOException {
        VrmlNode tn = app == null ? null : app.node("texture");
        if (tn == null) {
            return null;
        }
        Texture cached = textures.get(tn);
        if (cached != null || textures.containsKey(tn)) {
            return cached;
        }
        Texture t = switch (tn.typeName()) {
            case "ImageTexture" -> imageTexture(tn);
            case "PixelTexture" -> pixelTexture(tn);
            default -> {
                warnings.once("tex:" + tn.typeName(), tn.pos(), tn.typeName() + " is not converted");
                yield null;
            }
        };
        textures.put(tn, t);
        return t;
    }

    private Texture imageTexture(VrmlNode tn) throws IOException {
        Path base = tn.pos().file() == null ? Path.of(".") : tn.pos().file().toAbsolutePath().getParent();
        boolean rs = tn.bool("repeatS", true);
        boolean rt = tn.bool("repeatT", true);
        for (String url : tn.strings("url")) {
            String u = url.trim();
            if (u.matches("(?i)(https?|ftp|urn):.*")) {
                continue;
            }
            if (u.startsWith("file:")) {
                u = u.substring(5).replaceFirst("^//(localhost)?", "");
            }
            Path p = base.resolve(u).normalize();
            if (!Files.isRegularFile(p)) {
                continue;
            }
            byte[] bytes = Files.readAllBytes(p);
            String mime = Texture.sniffMimeType(bytes);
            if (mime == null) {
                BufferedImage img = ImageIO.read(p.toFile());
                if (img == null) {
                    warnings.add(tn.pos(), "ImageTexture " + url + ": unreadable image format");
                    return null;
                }
                bytes = png(img);
                mime = "image/png";
            }
            return new Texture(bytes, mime, rs, rt, null);
        }
        warnings.add(tn.pos(), "ImageTexture: none of " + tn.strings("url")
                + " is a readable local file; drawn untextured");
        return null;
    }

    private Texture pixelTexture(VrmlNode tn) throws IOException {
        Object v = tn.get("image");
        if (!(v instanceof int[] im) || im[0] == 0 || im[1] == 0 || im[2] == 0) {
            return null;
        }
        int w = im[0];
        int h = im[1];
        int comps = im[2];
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int p = im[3 + y * w + x];
                int r;
                int g;
                int b;
                int a = 255;
                switch (comps) {
                    case 1 -> r = g = b = p & 0xff;
                    case 2 -> {
                        r = g = b = (p >> 8) & 0xff;
                        a = p & 0xff;
                    }
                    case 3 -> {
                        r = (p >> 16) & 0xff;
                        g = (p >> 8) & 0xff;
                        b = p & 0xff;
                    }
                    default -> {
                        r = (p >>> 24) & 0xff;
                        g = (p >> 16) & 0xff;
                        b = (p >> 8) & 0xff;
                        a = p & 0xff;
                    }
                }
                img.setRGB(x, h - 1 - y, (a << 24) | (r << 16) | (g << 8) | b); // VRML's first row is the bottom
            }
        }
        return new Texture(png(img), "image/png", tn.bool("repeatS", true), tn.bool("repeatT", true), null);
    }

    private static byte[] png(BufferedImage img) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }
}
