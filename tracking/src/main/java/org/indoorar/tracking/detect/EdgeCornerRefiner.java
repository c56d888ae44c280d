package org.indoorar.tracking.detect;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.opencv.core.Mat;

/**
 * Makes a marker's corners precise by fitting lines to its four outer border edges: the thesis's
 * "corners determined by line fitting to the edges" (Section 3.3.2).
 *
 * <p>For each edge of the rough quadrilateral (OpenCV's polygon corners, whole pixels) it takes the
 * pixels of a band a few pixels wide along the edge, leaving out the ends near the corners, and fits
 * to their grey values the model of a straight, blurred step between the black border and the white
 * margin: I = D + (B - D) C(d - c - k s; w), where d is a pixel's distance from the current edge line
 * and s its position along the edge (ideal pixels), C the share of a one-pixel-wide footprint on the
 * light side of an edge blurred by a Gaussian of sigma w, and c and k move and turn the line. The fit
 * is a damped Gauss-Newton (five unknowns per edge) with Huber weights on the grey residuals, so that
 * clutter or glare in the band counts little. Each pixel enters at its own position: there is no
 * interpolation, and no bias from the phase of the pixel grid. Pixels are moved into ideal
 * (undistorted) pixels first, where the border edges are straight; each corner is the intersection
 * of its two edges' lines, moved back into raw pixels. A second pass fits again in the band centred
 * on the fitted edges, unless the first moved no edge end by more than 0.2 px.
 *
 * <p>On the synthetic benchmark (blur 0.7 px, noise 3 grey levels, JPEG) the corners land within
 * about 0.02 px of the true projection on average, against about 0.75 px for OpenCV's corners.
 *
 * <p>Safety: a marker whose edges have too few pixels or too little contrast, whose fit fails, or
 * whose refined corners move further than the band allowed keeps its rough corners (and
 * {@link Result#refined()} says so).
 *
 * <p>Frames and units: raw image pixels in and out (OpenCV's convention, pixel centres at integers).
 * An instance holds no mutable state: it can serve several threads.
 */
public final class EdgeCornerRefiner {

    /**
     * Parameters of the edge fit.
     *
     * @param maxSearchPx       half width (pixels) of the band of pixels the first pass fits around each
     *                          rough edge; default 2.5 (OpenCV's polygon corners are within about 1.5 px
     *                          of the truth). The second pass uses at most 1.5 px around the fitted edge.
     * @param maxSearchBitShare the band never reaches further than this share of one bit cell, so that it
     *                          cannot take in the border's inner edge; default 0.45 (never below 1.25 px)
     * @param endMargin         share of each edge left out at both ends, where the neighbouring edge and
     *                          the blurred corner disturb the profile; default 0.12
     * @param minContrast       the least difference (grey levels) between the black border and the white
     *                          margin for an edge to be fitted; default 20
     * @param passes            number of fit passes; default 2
     * @param maxStrips         the most strips across an edge that one fit takes its pixels from: an edge
     *                          longer than this (pixels, between its left-out ends) is sampled by this many
     *                          strips one pixel wide, evenly spaced along it, instead of by every pixel of
     *                          its band, so that a near marker costs no more than a far one; 0: every pixel
     *                          of the band. Default {@link #DEFAULT_MAX_STRIPS}
     */
    public record Settings(double maxSearchPx, double maxSearchBitShare, double endMargin,
                           double minContrast, int passes, int maxStrips) {
        /**
         * Strips per edge by default: every pixel of the edges of a marker up to about 57 px wide (a 200 mm
         * marker 2 m away at 640x480 and 60 degrees), where the pose's jitter is measured; fewer strips
         * made it grow (20 strips: 1.22 mm RMS raw at 2 m on the synthetic still camera, against 0.81 mm on
         * every pixel and 0.84 mm on 40 strips).
         */
        public static final int DEFAULT_MAX_STRIPS = 48;
        public static final Settings DEFAULT = new Settings(3.0, 0.45, 0.08, 20, 2, DEFAULT_MAX_STRIPS);

        public Settings {
            if (!(maxSearchPx > 0) || !(maxSearchBitShare > 0) || !(endMargin >= 0 && endMargin < 0.5)
                    || !(minContrast >= 0) || passes < 1 || maxStrips < 0 || (maxStrips > 0 && maxStrips < 4)) {
                throw new IllegalArgumentException("invalid edge refiner settings");
            }
        }

        /** With the default number of strips per edge. */
        public Settings(double maxSearchPx, double maxSearchBitShare, double endMargin, double minContrast,
                        int passes) {
            this(maxSearchPx, maxSearchBitShare, endMargin, minContrast, passes, DEFAULT_MAX_STRIPS);
        }

        /** The same settings with another number of strips per edge (0: every pixel of the band). */
        public Settings withMaxStrips(int strips) {
            return new Settings(maxSearchPx, maxSearchBitShare, endMargin, minContrast, passes, strips);
        }
    }

    /**
     * The refined detection.
     *
     * @param detection the marker with its refined corners (or its rough ones when {@code refined} is false)
     * @param refined   whether the edge fit succeeded
     * @param edgeResidual root mean square grey-level residual of the edge model over the four edges
     *                     (noise plus model error; NaN when not refined)
     */
    public record Result(MarkerDetection detection, boolean refined, double edgeResidual) {
    }

    /** A pass that moved no edge end further than this (pixels) ends the refinement. */
    private static final double SETTLED_PX = 0.2;

    private final Settings settings;

    public EdgeCornerRefiner(Settings settings) {
        this.settings = settings;
    }

    public EdgeCornerRefiner() {
        this(Settings.DEFAULT);
    }

    public Settings settings() {
        return settings;
    }

    /**
     * Refines every detection of one image.
     *
     * @param grey        the image the detections came from, 8-bit grey (CV_8UC1)
     * @param detections  rough detections, raw pixels
     * @param bitsPerSide cells along one side of the marker including the black border (dictionary
     *                    bits + 2)
     * @param intrinsics  the camera, for its lens distortion (null: straight lines in raw pixels)
     */
    public List<Result> refine(Mat grey, List<MarkerDetection> detections, int bitsPerSide,
                               CameraIntrinsics intrinsics) {
        LensModel lens = intrinsics == null ? LensModel.none() : new LensModel(intrinsics);
        List<Result> out = new ArrayList<>(detections.size());
        for (MarkerDetection d : detections) {
            out.add(refine(grey, d, bitsPerSide, lens));
        }
        return out;
    }

    /** Refines one detection; see {@link #refine(Mat, List, int, CameraIntrinsics)}. */
    public Result refine(Mat grey, MarkerDetection rough, int bitsPerSide, CameraIntrinsics intrinsics) {
        return refine(grey, rough, bitsPerSide, intrinsics == null ? LensModel.none() : new LensModel(intrinsics));
    }

    private Result refine(Mat grey, MarkerDetection rough, int bitsPerSide, LensModel lens) {
        double bitPx = rough.meanSidePx() / bitsPerSide;
        double search = Math.max(1.25, Math.min(settings.maxSearchPx(), settings.maxSearchBitShare() * bitPx));
        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            minX = Math.min(minX, rough.x(i));
            maxX = Math.max(maxX, rough.x(i));
            minY = Math.min(minY, rough.y(i));
            maxY = Math.max(maxY, rough.y(i));
        }
        double pad = search + 3;
        GreyPatch patch = GreyPatch.copy(grey, minX - pad, minY - pad, maxX + pad, maxY + pad);

        double[] corners = rough.corners();
        double rms = Double.NaN;
        for (int pass = 0; pass < settings.passes(); pass++) {
            double halfWidth = search;
            Fit fit = fitOnce(patch, corners, halfWidth, lens);
            if (fit == null) {
                return new Result(rough, false, Double.NaN);
            }
            corners = fit.corners;
            rms = fit.rms;
            if (fit.maxMovePx() < SETTLED_PX) {
                break; // the band was already centred on the edges: another pass would change nothing
            }
        }
        double allowed = search + 1.5;
        for (int i = 0; i < 4; i++) {
            double dx = corners[2 * i] - rough.x(i);
            double dy = corners[2 * i + 1] - rough.y(i);
            if (!(Math.hypot(dx, dy) <= allowed)) {
                return new Result(rough, false, Double.NaN);
            }
        }
        return new Result(rough.withCorners(corners), true, rms);
    }

    /** Corners of one pass, the edge-model residual, and how far (pixels) the pass moved the furthest edge end. */
    private record Fit(double[] corners, double rms, double maxMovePx) {
    }

    /** One fit pass from the given corners (raw pixels); null when an edge cannot be fitted. */
    private Fit fitOnce(GreyPatch patch, double[] raw, double halfWidth, LensModel lens) {
        double[] c = new double[8];
        double[] p = new double[2];
        for (int i = 0; i < 4; i++) {
            p[0] = raw[2 * i];
            p[1] = raw[2 * i + 1];
            lens.undistort(p);
            c[2 * i] = p[0];
            c[2 * i + 1] = p[1];
        }
        // Orientation: the outward normal of edge a->b is (uy, -ux) for OpenCV's clockwise (in image,
        // y down) corner order; a mirrored quadrilateral flips it.
        double area = 0;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            area += c[2 * i] * c[2 * j + 1] - c[2 * j] * c[2 * i + 1];
        }
        double sign = area >= 0 ? 1 : -1;
        double[][] lines = new double[4][];
        double sumSq = 0;
        double maxMove = 0;
        for (int e = 0; e < 4; e++) {
            int f = (e + 1) % 4;
            double[] line = fitEdge(patch, lens, c[2 * e], c[2 * e + 1], c[2 * f], c[2 * f + 1],
                    raw[2 * e], raw[2 * e + 1], raw[2 * f], raw[2 * f + 1], sign, halfWidth);
            if (line == null) {
                return null;
            }
            lines[e] = line;
            sumSq += line[3] * line[3];
            maxMove = Math.max(maxMove, line[4]);
        }
        double[] out = new double[8];
        for (int i = 0; i < 4; i++) {
            double[] l1 = lines[(i + 3) % 4];
            double[] l2 = lines[i];
            double det = l1[0] * l2[1] - l1[1] * l2[0];
            if (Math.abs(det) < 0.05) {
                return null;
            }
            p[0] = (l1[2] * l2[1] - l1[1] * l2[2]) / det;
            p[1] = (l1[0] * l2[2] - l1[2] * l2[0]) / det;
            lens.distort(p);
            out[2 * i] = p[0];
            out[2 * i + 1] = p[1];
        }
        return new Fit(out, Math.sqrt(sumSq / 4), maxMove);
    }

    /**
     * Fits one border edge to the pixels of a band around it: the model of a blurred step,
     * I = D + (B - D) Phi((d - c - k s) / w), where d is a pixel's distance from the current line
     * along the outward normal and s its position along the edge from the edge's middle (ideal pixels),
     * D the dark border, B the white margin, w the blur; c and k move and turn the line. Solved by
     * damped Gauss-Newton with Huber weights on the grey residuals. Each pixel enters at its own
     * position, so there is no interpolation and no bias from the pixel grid's phase.
     *
     * @return {a, b, c, residual grey RMS} with a x + b y = c in ideal pixels, (a, b) the unit outward
     *         normal; null when the edge is too short, too faint or the fit fails
     */
    private double[] fitEdge(GreyPatch patch, LensModel lens, double ax, double ay, double bx, double by,
                             double rawAx, double rawAy, double rawBx, double rawBy, double sign, double hw) {
        double len = Math.hypot(bx - ax, by - ay);
        if (len < 4) {
            return null;
        }
        double ux = (bx - ax) / len;
        double uy = (by - ay) / len;
        double nx = sign * uy;
        double ny = -sign * ux;
        double sMin = settings.endMargin() * len - len / 2;
        double sMax = len / 2 - settings.endMargin() * len;
        double mx = (ax + bx) / 2;
        double my = (ay + by) / 2;
        Band band = new Band();
        int strips = settings.maxStrips();
        if (strips > 0 && sMax - sMin > strips) {
            bandStrips(patch, lens, band, mx, my, ux, uy, nx, ny, sMin, sMax, strips, hw);
        } else if (!bandAll(patch, lens, band, mx, my, ux, uy, nx, ny, sMin, sMax, hw,
                rawAx, rawAy, rawBx, rawBy)) {
            return null;
        }
        int m = band.m;
        double[] ss = band.s;
        double[] ds = band.d;
        double[] vs = band.v;
        if (m < 12) {
            return null;
        }
        // Start: dark and light levels from the darkest and lightest tenth of the band.
        double[] sortedV = java.util.Arrays.copyOf(vs, m);
        java.util.Arrays.sort(sortedV);
        double dark = sortedV[m / 10];
        double light = sortedV[m - 1 - m / 10];
        double[] par = {0, 0, dark, light, 0.7}; // c, k, D, B, w
        if (par[3] - par[2] < settings.minContrast()) {
            return null;
        }
        double[] w = new double[m];
        java.util.Arrays.fill(w, 1.0);
        double lambda = 1e-3;
        double[] res = new double[m];
        double[] trialRes = new double[m];
        double cost = cost(par, ss, ds, vs, w, m, res);
        double[] jtj = new double[25];
        double[] jtr = new double[5];
        double[] jr = new double[5];
        for (int iter = 0; iter < 10; iter++) {
            java.util.Arrays.fill(jtj, 0);
            java.util.Arrays.fill(jtr, 0);
            double contrast = par[3] - par[2];
            for (int i = 0; i < m; i++) {
                double e = ds[i] - par[0] - par[1] * ss[i];
                double zp = (e + 0.5) / par[4];
                double zm = (e - 0.5) / par[4];
                double cp = normalCdf(zp);
                double cm = normalCdf(zm);
                double cover = par[4] * (psi(zp, cp) - psi(zm, cm));
                double r = vs[i] - (par[2] + contrast * cover);
                double g = contrast * (cp - cm);
                jr[0] = -g;
                jr[1] = -g * ss[i];
                jr[2] = 1 - cover;
                jr[3] = cover;
                jr[4] = contrast * (phi(zp) - phi(zm));
                for (int a = 0; a < 5; a++) {
                    jtr[a] += w[i] * jr[a] * r;
                    for (int b = 0; b <= a; b++) {
                        jtj[a * 5 + b] += w[i] * jr[a] * jr[b];
                    }
                }
            }
            double[] step = null;
            double newCost = Double.POSITIVE_INFINITY;
            double[] trial = new double[5];
            for (int tries = 0; tries < 6; tries++) {
                step = solve5(jtj, jtr, lambda);
                if (step != null) {
                    for (int a = 0; a < 5; a++) {
                        trial[a] = par[a] + step[a];
                    }
                    if (trial[4] > 0.02) {
                        newCost = cost(trial, ss, ds, vs, w, m, trialRes);
                    }
                }
                if (newCost < cost) {
                    break;
                }
                lambda *= 10;
            }
            if (!(newCost < cost)) {
                break;
            }
            boolean small = Math.abs(step[0]) < 1e-3 && Math.abs(step[1]) < 1e-5;
            System.arraycopy(trial, 0, par, 0, 5);
            lambda = Math.max(1e-6, lambda / 10);
            double[] swap = res;
            res = trialRes;
            trialRes = swap;
            // Huber weights on the grey residuals, the scale from their mean absolute value
            // (1.25 times it is the sigma of Gaussian noise).
            double sumAbs = 0;
            for (int i = 0; i < m; i++) {
                sumAbs += Math.abs(res[i]);
            }
            double kHuber = 2.5 * Math.max(1.0, 1.2533 * sumAbs / m);
            cost = 0;
            for (int i = 0; i < m; i++) {
                double a = Math.abs(res[i]);
                w[i] = a <= kHuber ? 1.0 : kHuber / a;
                cost += w[i] * res[i] * res[i];
            }
            if (small) {
                break;
            }
        }
        double contrast = par[3] - par[2];
        if (!(contrast >= settings.minContrast()) || !(par[4] > 0.02 && par[4] < 4) || !(Math.abs(par[0]) <= hw + 0.5)
                || !(Math.abs(par[1]) < 0.2)) {
            return null;
        }
        // The edge: points (s, c + k s) in the (u, n) frame at the midpoint.
        double px = mx + nx * par[0];
        double py = my + ny * par[0];
        double dx = ux + nx * par[1];
        double dy = uy + ny * par[1];
        double dl = Math.hypot(dx, dy);
        dx /= dl;
        dy /= dl;
        double la = sign * dy;
        double lb = -sign * dx;
        return new double[] {la, lb, la * px + lb * py, Math.sqrt(cost / m), Math.abs(par[0]) + Math.abs(par[1]) * len / 2};
    }

    /** The pixels an edge fit takes: position along the edge, distance across it, grey value. */
    private static final class Band {
        double[] s = new double[256];
        double[] d = new double[256];
        double[] v = new double[256];
        int m;

        void add(double si, double di, double vi) {
            if (m == s.length) {
                s = java.util.Arrays.copyOf(s, 2 * m);
                d = java.util.Arrays.copyOf(d, 2 * m);
                v = java.util.Arrays.copyOf(v, 2 * m);
            }
            s[m] = si;
            d[m] = di;
            v[m] = vi;
            m++;
        }
    }

    /**
     * Every pixel of the band around an edge (along it from sMin to sMax, across it within hw), ideal
     * pixels relative to the edge's middle; false when the band misses the patch.
     */
    private static boolean bandAll(GreyPatch patch, LensModel lens, Band band, double mx, double my, double ux,
                                   double uy, double nx, double ny, double sMin, double sMax, double hw,
                                   double rawAx, double rawAy, double rawBx, double rawBy) {
        // within the patch (outside it every sample is NaN): however far an absurd lens model throws
        // the raw ends, the scan stays the patch's size
        int x0 = Math.max(patch.left(), (int) Math.floor(Math.min(rawAx, rawBx) - hw - 2));
        int x1 = Math.min(patch.right(), (int) Math.ceil(Math.max(rawAx, rawBx) + hw + 2));
        int y0 = Math.max(patch.top(), (int) Math.floor(Math.min(rawAy, rawBy) - hw - 2));
        int y1 = Math.min(patch.bottom(), (int) Math.ceil(Math.max(rawAy, rawBy) + hw + 2));
        if (x1 < x0 || y1 < y0) {
            return false;
        }
        // The box around a diagonal edge holds far more pixels than the band, and moving a pixel into
        // ideal pixels is the costly step with a lens model: leave out first the pixels far from the raw
        // chord between the raw corners. Far means more than twice the band's half width (a lens can
        // stretch distances) plus twice the bow of the edge in raw pixels (the ideal middle, distorted,
        // against the chord), plus a margin: no pixel of the band is ever left out by this.
        double cx = rawBx - rawAx;
        double cy = rawBy - rawAy;
        double chord = Math.hypot(cx, cy);
        double rnx = chord > 0 ? -cy / chord : 0;
        double rny = chord > 0 ? cx / chord : 0;
        double[] mid = {mx, my};
        lens.distort(mid);
        double bow = Math.abs((mid[0] - rawAx) * rnx + (mid[1] - rawAy) * rny);
        double rawMax = chord > 0 && Double.isFinite(bow) ? 2 * (hw + 1) + 2 * bow + 1 : Double.POSITIVE_INFINITY;
        double[] q = new double[2];
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                if (Math.abs((x - rawAx) * rnx + (y - rawAy) * rny) > rawMax) {
                    continue;
                }
                double v = patch.sampleAt(x, y);
                if (Double.isNaN(v)) {
                    continue;
                }
                q[0] = x;
                q[1] = y;
                lens.undistort(q);
                double s = (q[0] - mx) * ux + (q[1] - my) * uy;
                double d = (q[0] - mx) * nx + (q[1] - my) * ny;
                if (s < sMin || s > sMax || Math.abs(d) > hw) {
                    continue;
                }
                band.add(s, d, v);
            }
        }
        return true;
    }

    /**
     * The band's pixels in {@code strips} strips one pixel wide across the edge, their middles evenly
     * spaced from sMin to sMax: each pixel still enters at its own position, and the number of pixels
     * no longer grows with the edge's length. A strip is scanned in the raw pixels around its ends
     * (distorted back), so that its cost does not depend on the edge's direction either.
     */
    private static void bandStrips(GreyPatch patch, LensModel lens, Band band, double mx, double my, double ux,
                                   double uy, double nx, double ny, double sMin, double sMax, int strips,
                                   double hw) {
        double step = (sMax - sMin) / strips;
        double[] q = new double[2];
        for (int j = 0; j < strips; j++) {
            double sc = sMin + (j + 0.5) * step;
            double minX = Double.MAX_VALUE;
            double minY = Double.MAX_VALUE;
            double maxX = -Double.MAX_VALUE;
            double maxY = -Double.MAX_VALUE;
            for (int corner = 0; corner < 4; corner++) {
                double along = sc + ((corner & 1) == 0 ? -0.5 : 0.5);
                double across = (corner & 2) == 0 ? -hw : hw;
                q[0] = mx + along * ux + across * nx;
                q[1] = my + along * uy + across * ny;
                lens.distort(q);
                minX = Math.min(minX, q[0]);
                maxX = Math.max(maxX, q[0]);
                minY = Math.min(minY, q[1]);
                maxY = Math.max(maxY, q[1]);
            }
            int x0 = Math.max(patch.left(), (int) Math.floor(minX - 1));
            int x1 = Math.min(patch.right(), (int) Math.ceil(maxX + 1));
            int y0 = Math.max(patch.top(), (int) Math.floor(minY - 1));
            int y1 = Math.min(patch.bottom(), (int) Math.ceil(maxY + 1));
            if (x1 < x0 || y1 < y0 || (long) (x1 - x0 + 1) * (y1 - y0 + 1) > 4096) {
                continue; // off the patch, or a lens model that throws the strip across the image
            }
            // half-open in s: strips one pixel apart share no pixel
            scan(patch, lens, band, x0, x1, y0, y1, mx, my, ux, uy, nx, ny,
                    Math.max(sMin, sc - 0.5), Math.min(sMax, Math.nextDown(sc + 0.5)), hw);
        }
    }

    /** Adds the pixels of a raw-pixel box that lie in the band, s in [sMin, sMax] and |d| <= hw. */
    private static void scan(GreyPatch patch, LensModel lens, Band band, int x0, int x1, int y0, int y1, double mx,
                             double my, double ux, double uy, double nx, double ny, double sMin, double sMax,
                             double hw) {
        double[] q = new double[2];
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                double v = patch.sampleAt(x, y);
                if (Double.isNaN(v)) {
                    continue;
                }
                q[0] = x;
                q[1] = y;
                lens.undistort(q);
                double s = (q[0] - mx) * ux + (q[1] - my) * uy;
                double d = (q[0] - mx) * nx + (q[1] - my) * ny;
                if (s < sMin || s > sMax || Math.abs(d) > hw) {
                    continue;
                }
                band.add(s, d, v);
            }
        }
    }

    private static final double INV_SQRT_2PI = 1 / Math.sqrt(2 * Math.PI);

    /** Weighted sum of squared grey residuals of the edge model; the residuals go into {@code res}. */
    private static double cost(double[] par, double[] ss, double[] ds, double[] vs, double[] w, int m, double[] res) {
        double contrast = par[3] - par[2];
        double sum = 0;
        for (int i = 0; i < m; i++) {
            double r = vs[i] - (par[2] + contrast * cover(ds[i] - par[0] - par[1] * ss[i], par[4]));
            res[i] = r;
            sum += w[i] * r * r;
        }
        return sum;
    }

    /**
     * The share of a pixel (one pixel wide across the edge, centred at distance e from the edge, pixels)
     * that lies on the light side of an edge blurred by a Gaussian of sigma w: the integral of
     * Phi((t) / w) for t in [e - 1/2, e + 1/2]. Modelling the pixel's area keeps the edge's position
     * well determined even when the image is sharp and the edge is aligned with the pixel grid.
     */
    static double cover(double e, double w) {
        double zp = (e + 0.5) / w;
        double zm = (e - 0.5) / w;
        return w * (psi(zp, normalCdf(zp)) - psi(zm, normalCdf(zm)));
    }

    /** An antiderivative of Phi: z Phi(z) + phi(z). */
    private static double psi(double z, double cdf) {
        return z * cdf + phi(z);
    }

    /** The standard normal density, from a table (linear interpolation; error below 1e-7). */
    private static double phi(double z) {
        return lookup(PHI_TABLE, z, 0);
    }

    private static final double TABLE_RANGE = 8;
    private static final int TABLE_PER_UNIT = 512;
    private static final double[] CDF_TABLE = table(true);
    private static final double[] PHI_TABLE = table(false);

    private static double[] table(boolean cdf) {
        int n = (int) (2 * TABLE_RANGE * TABLE_PER_UNIT) + 1;
        double[] t = new double[n];
        for (int i = 0; i < n; i++) {
            double z = -TABLE_RANGE + i / (double) TABLE_PER_UNIT;
            t[i] = cdf ? normalCdfExact(z) : Math.exp(-0.5 * z * z) * INV_SQRT_2PI;
        }
        return t;
    }

    private static double lookup(double[] table, double z, double high) {
        double u = (z + TABLE_RANGE) * TABLE_PER_UNIT;
        if (!(u > 0)) {
            return table[0];
        }
        if (u >= table.length - 1) {
            return high == 0 ? 0 : table[table.length - 1];
        }
        int i = (int) u;
        double f = u - i;
        return table[i] + (table[i + 1] - table[i]) * f;
    }

    /** The standard normal distribution function, from a table (error below 2e-7). */
    static double normalCdf(double z) {
        return lookup(CDF_TABLE, z, 1);
    }

    /** The standard normal distribution function by Abramowitz and Stegun 7.1.26 (error below 1.5e-7). */
    static double normalCdfExact(double z) {
        double x = Math.abs(z) / Math.sqrt(2);
        double t = 1 / (1 + 0.3275911 * x);
        double y = 1 - (((((1.061405429 * t - 1.453152027) * t) + 1.421413741) * t - 0.284496736) * t + 0.254829592)
                * t * Math.exp(-x * x);
        return z >= 0 ? 0.5 * (1 + y) : 0.5 * (1 - y);
    }

    /** Solves (JtJ + lambda diag(JtJ)) x = Jtr for a symmetric 5x5 stored in the lower triangle; null if singular. */
    private static double[] solve5(double[] jtj, double[] jtr, double lambda) {
        double[][] a = new double[5][6];
        for (int i = 0; i < 5; i++) {
            for (int j = 0; j < 5; j++) {
                a[i][j] = i >= j ? jtj[i * 5 + j] : jtj[j * 5 + i];
            }
            a[i][i] *= 1 + lambda;
            a[i][5] = jtr[i];
        }
        for (int col = 0; col < 5; col++) {
            int piv = col;
            for (int r = col + 1; r < 5; r++) {
                if (Math.abs(a[r][col]) > Math.abs(a[piv][col])) {
                    piv = r;
                }
            }
            if (Math.abs(a[piv][col]) < 1e-12) {
                return null;
            }
            double[] tmp = a[col];
            a[col] = a[piv];
            a[piv] = tmp;
            for (int r = col + 1; r < 5; r++) {
                double f = a[r][col] / a[col][col];
                for (int k = col; k < 6; k++) {
                    a[r][k] -= f * a[col][k];
                }
            }
        }
        double[] x = new double[5];
        for (int r = 4; r >= 0; r--) {
            double s = a[r][5];
            for (int k = r + 1; k < 5; k++) {
                s -= a[r][k] * x[k];
            }
            x[r] = s / a[r][r];
        }
        return x;
    }

}
