package org.indoorar.scene.aug;

/**
 * A camera frame for the video background, free of any OpenCV type: {@code width x height}
 * pixels, rows top first, 3 bytes a pixel in R, G, B order. The array is owned by the frame:
 * {@link #of} copies it, so a frame can cross threads safely.
 *
 * @param width     pixels
 * @param height    pixels
 * @param rgb       width * height * 3 bytes, top row first
 * @param timeMillis the frame's timestamp, milliseconds from the video's start
 */
public record VideoFrame(int width, int height, byte[] rgb, long timeMillis) {

    public VideoFrame {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("frame size must be positive: " + width + "x" + height);
        }
        if (rgb == null || rgb.length != width * height * 3) {
            throw new IllegalArgumentException("a " + width + "x" + height + " RGB frame needs " + width * height * 3
                    + " bytes, got " + (rgb == null ? "null" : rgb.length));
        }
    }

    /** A frame holding a copy of {@code rgb}. */
    public static VideoFrame of(int width, int height, byte[] rgb, long timeMillis) {
        return new VideoFrame(width, height, rgb == null ? null : rgb.clone(), timeMillis);
    }

    /** Frames are usually converted from BGR (OpenCV's order): a copy with R and B swapped. */
    public static VideoFrame ofBgr(int width, int height, byte[] bgr, long timeMillis) {
        byte[] rgb = bgr.clone();
        for (int i = 0; i + 2 < rgb.length; i += 3) {
            byte t = rgb[i];
            rgb[i] = rgb[i + 2];
            rgb[i + 2] = t;
        }
        return new VideoFrame(width, height, rgb, timeMillis);
    }
}
