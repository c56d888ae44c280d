package org.indoorar.scene.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.jme3.texture.Image;
import java.nio.ByteBuffer;
import org.junit.jupiter.api.Test;

class SceneTexturesTest {

    private static int grey(Image img, int col, int rowFromBottom) {
        ByteBuffer b = img.getData(0);
        return b.get((rowFromBottom * img.getWidth() + col) * 3) & 0xff;
    }

    @Test
    void markerSheetPutsEveryCellWhereThePictureHasItWithTheQuietZoneAround() {
        // a 4-cell picture: only the top-left and bottom-right... cells black
        byte[] g = new byte[16];
        java.util.Arrays.fill(g, (byte) 255);
        g[0] = 0; // row 0 (top), col 0
        g[15] = 0; // row 3 (bottom), col 3
        Image img = SceneTextures.markerSheet(new MarkerPicture(1, 4, g));
        int ppc = SceneTextures.PIXELS_PER_CELL;
        int q = SceneTextures.QUIET_CELLS;
        int total = 4 + 2 * q;
        assertThat(img.getWidth()).isEqualTo(total * ppc);
        // texture rows are bottom first: the picture's top row is near the top of the image
        int topRowCentre = (total - 1 - q) * ppc + ppc / 2;
        int bottomRowCentre = q * ppc + ppc / 2;
        int leftColCentre = q * ppc + ppc / 2;
        int rightColCentre = (q + 3) * ppc + ppc / 2;
        assertThat(grey(img, leftColCentre, topRowCentre)).isEqualTo(SceneTextures.INK);
        assertThat(grey(img, rightColCentre, bottomRowCentre)).isEqualTo(SceneTextures.INK);
        assertThat(grey(img, rightColCentre, topRowCentre)).isEqualTo(SceneTextures.PAPER);
        assertThat(grey(img, leftColCentre, bottomRowCentre)).isEqualTo(SceneTextures.PAPER);
        // the black cell ends exactly on a texel boundary
        assertThat(grey(img, q * ppc, topRowCentre)).isEqualTo(SceneTextures.INK);
        assertThat(grey(img, q * ppc - 1, topRowCentre)).isEqualTo(SceneTextures.PAPER);
        assertThat(grey(img, (q + 1) * ppc, topRowCentre)).isEqualTo(SceneTextures.PAPER);
        // quiet zone all paper
        assertThat(grey(img, ppc / 2, ppc / 2)).isEqualTo(SceneTextures.PAPER);
    }

    @Test
    void surfaceTexturesTileWithoutSeams() {
        float[] n = SceneTextures.noise(256, 4, 4, 9);
        // the step across the wrap is no larger than steps inside
        double inside = 0;
        double wrap = 0;
        for (int y = 0; y < 256; y++) {
            inside = Math.max(inside, Math.abs(n[y * 256 + 128] - n[y * 256 + 127]));
            wrap = Math.max(wrap, Math.abs(n[y * 256] - n[y * 256 + 255]));
        }
        assertThat(wrap).isLessThan(3 * inside + 1e-3);
        assertThat(inside).isGreaterThan(0);
    }

    @Test
    void badPicturesAreRefused() {
        assertThatThrownBy(() -> new MarkerPicture(1, 6, new byte[35])).hasMessageContaining("35 grey levels");
        assertThatThrownBy(() -> new MarkerPicture(1, 2, new byte[4])).hasMessageContaining("3..64 cells");
    }
}
