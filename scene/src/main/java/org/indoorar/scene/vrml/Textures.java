package org.indoorar.scene.vrml;

import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.HashMap;
import java.util.Iterator;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.imageio.ImageReader;
import javax.imageio.stream.ImageInputStream;
import javax.imageio.stream.MemoryCacheImageInputStream;
import org.indoorar.gltf.Texture;
import org.indoorar.scene.vrml.parse.SourceText;
import org.indoorar.scene.vrml.parse.VrmlNode;

/**
 * The texture of an Appearance, embedded in the .glb: an ImageTexture's first readable local file
 * (PNG and JPEG as they are, GIF and other formats re-encoded as PNG), or a PixelTexture's pixels
 * as PNG. Each texture node is read once. URLs are resolved by {@link LocalFiles}: a file outside
 * the allowed folders is refused with a warning and left out. An image's size is read from its
 * header before anything is decoded, and one over {@link VrmlLimits#maxTexturePixels()} is an
 * error; an image that cannot be decoded is a warning (drawn untextured).
 */
final class Textures {

    private final Warnings warnings;
    private final LocalFiles files;
    private final VrmlLimits limits;
    private final Map<VrmlNode, Texture> textures = new HashMap<>();

    Textures(Warnings warnings, LocalFiles files, VrmlLimits limits) {
        this.warnings = warnings;
        this.files = files;
        this.limits = limits;
    }

    /** The texture of {@code app}, or null when it has none or it cannot be read (a warning says why). */
    Texture texture(VrmlNode app) throws IOException, VrmlException {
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

    private Texture imageTexture(VrmlNode tn) throws IOException, VrmlException {
        boolean rs = tn.bool("repeatS", true);
        boolean rt = tn.bool("repeatT", true);
        int refused = 0;
        for (String url : tn.strings("url")) {
            LocalFiles.Target target = files.resolve(url, tn.pos().file(), false);
            if (target.kind() == LocalFiles.Kind.REFUSED) {
                warnings.add(tn.pos(), LocalFiles.refused("ImageTexture", url));
                refused++;
                continue;
            }
            if (target.kind() != LocalFiles.Kind.LOCAL) {
                continue;
            }
            byte[] bytes;
            try {
                bytes = SourceText.readAtMost(target.path(), limits.maxFileBytes());
            } catch (VrmlException e) {
                throw error(tn, "ImageTexture \"" + url + "\": " + e.problem());
            }
            return image(tn, url, bytes, rs, rt);
        }
        if (refused < tn.strings("url").size()) { // a refused URL has had its warning
            warnings.add(tn.pos(), "ImageTexture: none of " + tn.strings("url")
                    + " is a readable local file; drawn untextured");
        }
        return null;
    }

    /**
     * The texture of an image file's bytes: its size checked from the header, PNG and JPEG kept as
     * they are, other formats decoded and re-encoded as PNG.
     */
    private Texture image(VrmlNode tn, String url, byte[] bytes, boolean rs, boolean rt) throws IOException,
            VrmlException {
        try (ImageInputStream in = new MemoryCacheImageInputStream(new ByteArrayInputStream(bytes))) {
            Iterator<ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) {
                warnings.add(tn.pos(), "ImageTexture " + url + ": unreadable image format");
                return null;
            }
            ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                long w = reader.getWidth(0);
                long h = reader.getHeight(0);
                if (w * h > limits.maxTexturePixels()) {
                    throw error(tn, "ImageTexture \"" + url + "\": " + w + " x " + h + " pixels, over the limit of "
                            + VrmlLimits.count(limits.maxTexturePixels()) + " pixels");
                }
                String mime = Texture.sniffMimeType(bytes);
                if (mime != null) {
                    return new Texture(bytes, mime, rs, rt, null);
                }
                BufferedImage img = reader.read(0);
                return new Texture(png(img), "image/png", rs, rt, null);
            } catch (VrmlException e) {
                throw e;
            } catch (IOException | RuntimeException e) {
                // a corrupt or truncated image (ImageIO's readers throw both kinds)
                warnings.add(tn.pos(), "ImageTexture " + url + ": the image cannot be decoded; drawn untextured");
                return null;
            } finally {
                reader.dispose();
            }
        }
    }

    private static VrmlException error(VrmlNode n, String message) {
        return new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), message);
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
