package org.indoorar.tracking.detect;

/**
 * The image of one small marker as its camera would form it: every cell of the marker (the black
 * border, the code's black and white bits) and a white margin around it, projected through the
 * homography of the four corners, integrated over each pixel's area and blurred by a Gaussian of width
 * w; the grey value of a pixel is then D + C (white share) + E (share beyond the margin), with D the
 * black level, C the contrast and E whatever lies past the margin.
 *
 * <p>Two operations on a candidate quadrilateral:
 * <ul>
 * <li>{@link #decode}: with the geometry fixed, the least-squares fit of every code of the dictionary
 * in each of its four rotations (D and C free for each), so the code whose image explains the pixels
 * best is the maximum-likelihood reading under Gaussian noise. Because each pixel is modelled with its
 * exact share of every cell, this reads markers whose cells are about one pixel wide, where sampling
 * cell centres (OpenCV's bit extraction) no longer can.</li>
 * <li>{@link #fit}: with the code fixed, the four corners, the blur and the levels by damped
 * Gauss-Newton (Levenberg-Marquardt, Huber weights on the grey residuals against clutter), over every
 * pixel of the marker at once. A marker only a few pixels wide has too few pixels along each edge for
 * {@link EdgeCornerRefiner}'s line fits; the whole image pins its corners to a few hundredths of a
 * pixel.</li>
 * </ul>
 *
 * <p>Rendering: each pixel is sampled at {@link CellRenderer#SAMPLES} x {@link CellRenderer#SAMPLES}
 * points; each point's cell (through the inverse homography) has a linear ramp one sample wide at the
 * cell boundaries, so the image is a continuous, differentiable function of the corners; the box-averaged coverage is blurred
 * by a discrete Gaussian of width w. Derivatives by the corners use the chain rule through the
 * homography (the blurred derivative of the coverage by the cell coordinates times the homography's
 * derivatives by the corners, which change little over the blur's few pixels and are interpolated
 * from a coarse grid); near the optimum a step reuses the last derivatives. The cost is that of
 * rendering a few hundred pixels a few times: about 0.2 ms to read a candidate, about 1 ms to fit one.
 *
 * <p>Frames and units: raw image pixels, OpenCV's convention (pixel centres at integers); corners in
 * the candidate's own order, which is clockwise in the image; a code's rotation r means that candidate
 * corner (i + r) mod 4 is the printed corner i. Lens distortion is ignored over the few pixels of a
 * small marker (its homography is taken in raw pixels).
 *
 * <p>The parts, each a class of its own: the {@link CellCodeBook} (every code's cells in each
 * rotation), the {@link CellRenderer} (a code's image at given corners and blur, and its derivatives;
 * with {@link CellBlur} and the {@link PixelRegion} it covers), the {@link CellDecoder}, the
 * {@link CellFitter} (with {@link CellLevels}, the grey levels of a render) and the
 * {@link CellShiftSearch}.
 *
 * <p>Not thread-safe: its parts keep their working buffers between calls.
 */
final class CellModel {

    /** One reading of a candidate: the best code and rotation, and the runner-up's error. */
    record Reading(int id, int rotation, double sse, int pixels, double dark, double contrast, double secondSse,
                   int secondId, int secondRotation) {
        /** Root mean square grey residual of the best code. */
        double rms() {
            return Math.sqrt(sse / pixels);
        }
    }

    /**
     * A code's image fitted to a candidate.
     *
     * @param corners  the fitted corners, in the candidate's order
     * @param blur     the fitted Gaussian width w, pixels
     * @param dark     the black level D
     * @param contrast the white minus black level C
     * @param rms      root mean square grey residual over the fitted pixels
     * @param pixels   pixels fitted
     */
    record Fitted(double[] corners, double blur, double dark, double contrast, double rms, int pixels) {
    }

    private final CellDecoder decoder;
    private final CellFitter fitter;
    private final CellShiftSearch shiftSearch;

    /**
     * @param printedBits for every id of the dictionary, its inner bits as printed (row-major, 1 white)
     * @param markerBits  inner bits per side (4 for a 4x4 dictionary)
     */
    CellModel(int[][] printedBits, int markerBits) {
        CellCodeBook book = new CellCodeBook(printedBits, markerBits);
        CellBlur blur = new CellBlur();
        CellRenderer renderer = new CellRenderer(book, blur);
        decoder = new CellDecoder(book, renderer, blur);
        fitter = new CellFitter(book, renderer);
        shiftSearch = new CellShiftSearch(book, renderer);
    }

    /**
     * Reads a candidate at fixed geometry: every code of the dictionary in each rotation is fitted by
     * least squares (D and C free) to the pixels that see the marker and its margin but almost nothing
     * beyond; returns the best and the runner-up, or null when too few pixels or no code fits with
     * positive contrast.
     *
     * @param corners the candidate's corners, raw pixels, clockwise in the image
     * @param blur    the Gaussian width w to model, pixels
     */
    Reading decode(GreyPatch img, double[] corners, double blur) {
        return decoder.decode(img, corners, blur);
    }

    /**
     * Fits one code's image to a candidate: its corners, blur and levels, starting from the given
     * corners; null when the fit cannot start (too few pixels, degenerate corners) or its corners run
     * further than {@code maxMovePx} from the start.
     *
     * @param corners  starting corners, raw pixels, clockwise in the image
     * @param blur     starting Gaussian width w, pixels
     * @param id       the code
     * @param rotation its rotation in the candidate's corner order
     */
    Fitted fit(GreyPatch img, double[] corners, double blur, int id, int rotation, double maxMovePx) {
        return fitter.fit(img, corners, blur, id, rotation, maxMovePx);
    }

    /**
     * The whole-pixel shift, within {@code radius} pixels each way, that best aligns the image of a code
     * rendered at the given corners with the image (see {@link CellShiftSearch}).
     *
     * @return {dx, dy} or null when nothing fits (degenerate corners, too few pixels, no contrast)
     */
    int[] bestShift(GreyPatch img, double[] corners, double blur, int id, int rotation, int radius) {
        return shiftSearch.bestShift(img, corners, blur, id, rotation, radius);
    }
}
