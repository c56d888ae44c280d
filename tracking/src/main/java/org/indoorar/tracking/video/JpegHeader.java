package org.indoorar.tracking.video;

/**
 * The size a JPEG declares in its frame header (SOF), found by walking its markers up to the
 * first scan, without decoding: a frame of another size than its video is refused before OpenCV
 * allocates for it.
 *
 * @param width  samples per line
 * @param height lines
 */
record JpegHeader(int width, int height) {

    /** The frame header of {@code jpeg}, or null when there is none before the first scan (or the data ends). */
    static JpegHeader read(byte[] jpeg) {
        int n = jpeg.length;
        if (n < 4 || (jpeg[0] & 0xff) != 0xff || (jpeg[1] & 0xff) != 0xd8) {
            return null;
        }
        int p = 2;
        while (p + 4 <= n) {
            if ((jpeg[p] & 0xff) != 0xff) {
                return null;
            }
            int marker = jpeg[p + 1] & 0xff;
            if (marker == 0xff) {
                p++; // fill byte
                continue;
            }
            if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {
                p += 2; // a marker without a length
                continue;
            }
            if (marker == 0xd9 || marker == 0xda) {
                return null; // end of image, or a scan, before any frame header
            }
            int length = (jpeg[p + 2] & 0xff) << 8 | (jpeg[p + 3] & 0xff);
            if (length < 2 || p + 2 + length > n) {
                return null;
            }
            boolean sof = marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
            if (sof) {
                if (length < 7) {
                    return null;
                }
                int height = (jpeg[p + 5] & 0xff) << 8 | (jpeg[p + 6] & 0xff);
                int width = (jpeg[p + 7] & 0xff) << 8 | (jpeg[p + 8] & 0xff);
                return new JpegHeader(width, height);
            }
            p += 2 + length;
        }
        return null;
    }
}
