package org.indoorar.scene.video;

import java.util.Objects;

/**
 * The printed pattern of one marker at one pixel per cell: the black border included, no quiet
 * zone; row 0 is the top row of the printed marker (toward its up direction), column 0 its left
 * (0 black, 255 white; other values are kept as grey). Made by the caller from the real dictionary
 * (e.g. OpenCV's {@code generateImageMarker} with a side of {@code cells} pixels).
 *
 * @param markerId the marker's id in its dictionary
 * @param cells    cells along one side (the dictionary's bits plus two border cells)
 * @param grey     cells x cells grey levels, row by row
 */
public record MarkerPicture(int markerId, int cells, byte[] grey) {

    public MarkerPicture {
        Objects.requireNonNull(grey, "grey");
        if (cells < 3 || cells > 64) {
            throw new IllegalArgumentException("a marker has 3..64 cells a side, got " + cells);
        }
        if (grey.length != cells * cells) {
            throw new IllegalArgumentException("marker " + markerId + ": " + grey.length + " grey levels for "
                    + cells + "x" + cells + " cells");
        }
        grey = grey.clone();
    }

    /** The grey level of a cell (row 0 at the top), 0..255. */
    public int cell(int row, int col) {
        return grey[row * cells + col] & 0xff;
    }

    @Override
    public byte[] grey() {
        return grey.clone();
    }
}
