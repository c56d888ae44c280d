package org.indoorar.tracking.synth;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.video.Frame;
import org.joml.Matrix3d;
import org.joml.Quaterniond;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfDouble;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.MatOfPoint3f;
import org.opencv.core.Point;
import org.opencv.core.Point3;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.core.TermCriteria;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

/**
 * Renders synthetic camera frames of a {@link SynthScene} at exact camera poses, with exact ground
 * truth.
 *
 * <p>How a frame is made:
 * <ol>
 * <li>The background: every pixel's ray (pinhole, double precision, relative to the camera centre so
 * world coordinates of 5,000,000 m lose nothing) is intersected with the scene's surfaces; the nearest
 * hit looks up that surface's texture (walls with clutter, floor tiles, ceiling panels).</li>
 * <li>Each marker facing the camera, farthest first: OpenCV's own marker image
 * ({@code generateImageMarker}) with its white margin is warped by the homography of its exact pose,
 * at {@link RenderSettings#supersampling()} samples per pixel per axis, then averaged (exact area
 * coverage), and blended over the background by its warped coverage mask.</li>
 * <li>Lens distortion (optional): the ideal image is resampled at the undistorted position of every
 * output pixel (iterative undistortion to 1e-6 px).</li>
 * <li>Gaussian blur, Gaussian noise.</li>
 * </ol>
 *
 * <p>The pixel-centre convention is OpenCV's: pixel (0, 0)'s centre is at (0, 0) and an image's outer
 * edge at -0.5. The source marker image's outer edge (-0.5 .. S-0.5) is mapped onto the projection of
 * the margin's outer corners, and supersampled pixel U maps to (U + 0.5) / k - 0.5. So the black
 * square's corners land where {@code Calib3d.projectPoints} says, which is what {@link MarkerTruth}
 * reports.
 *
 * <p>Not thread-safe; one renderer per thread. {@link #close()} releases the textures.
 */
public final class SyntheticRenderer implements AutoCloseable {

    /** Texture resolution, pixels per metre (4 mm a texel). */
    static final double TEXELS_PER_METRE = 250;
    /** Texture tile size in texels (the texture repeats every 4.096 m). */
    static final int TILE = 1024;
    private static final int MAX_CELL_PX = 64;

    private final SynthScene scene;
    private final CameraIntrinsics intrinsics;
    private final RenderSettings settings;
    private final Dictionary dictionary;
    private final int bitsPerSide;
    private final Mat atlas;
    private final boolean distort;
    private final int padLeft;
    private final int padTop;
    private final int canvasW;
    private final int canvasH;
    private final Mat mapX;
    private final Mat mapY;
    private final double[] rayX;
    private final double[] rayY;
    private final Map<Long, MarkerImage> markerImages = new HashMap<>();
    private Mat vignette;

    private record MarkerImage(Mat image, int marginPx) {
    }

    public SyntheticRenderer(SynthScene scene, CameraIntrinsics intrinsics, RenderSettings settings) {
        OpenCvNatives.load();
        this.scene = Objects.requireNonNull(scene, "scene");
        this.intrinsics = Objects.requireNonNull(intrinsics, "intrinsics");
        this.settings = Objects.requireNonNull(settings, "settings");
        this.dictionary = Objdetect.getPredefinedDictionary(scene.library().dictionary().opencvId());
        this.bitsPerSide = scene.library().dictionary().markerBits() + 2;
        this.atlas = Textures.atlas(TILE, settings.clutter(), settings.seed());

        double[] dist = intrinsics.distortion();
        boolean anyDist = false;
        for (double d : dist) {
            anyDist |= d != 0;
        }
        distort = settings.lensDistortion() && anyDist;
        int w = intrinsics.width();
        int h = intrinsics.height();
        if (distort) {
            float[] ideal = undistortAll(w, h);
            double minX = 0;
            double minY = 0;
            double maxX = w - 1;
            double maxY = h - 1;
            for (int i = 0; i < ideal.length; i += 2) {
                minX = Math.min(minX, ideal[i]);
                maxX = Math.max(maxX, ideal[i]);
                minY = Math.min(minY, ideal[i + 1]);
                maxY = Math.max(maxY, ideal[i + 1]);
            }
            padLeft = (int) Math.min(w, Math.ceil(-minX) + 2);
            padTop = (int) Math.min(h, Math.ceil(-minY) + 2);
            canvasW = (int) Math.min(3L * w, padLeft + (long) Math.ceil(maxX) + 3);
            canvasH = (int) Math.min(3L * h, padTop + (long) Math.ceil(maxY) + 3);
            float[] mx = new float[w * h];
            float[] my = new float[w * h];
            for (int i = 0; i < w * h; i++) {
                mx[i] = ideal[2 * i] + padLeft;
                my[i] = ideal[2 * i + 1] + padTop;
            }
            mapX = new Mat(h, w, CvType.CV_32FC1);
            mapY = new Mat(h, w, CvType.CV_32FC1);
            mapX.put(0, 0, mx);
            mapY.put(0, 0, my);
        } else {
            padLeft = 0;
            padTop = 0;
            canvasW = w;
            canvasH = h;
            mapX = null;
            mapY = null;
        }
        rayX = new double[canvasW];
        rayY = new double[canvasH];
        for (int u = 0; u < canvasW; u++) {
            rayX[u] = (u - padLeft - intrinsics.cx()) / intrinsics.fx();
        }
        for (int v = 0; v < canvasH; v++) {
            rayY[v] = (v - padTop - intrinsics.cy()) / intrinsics.fy();
        }
    }

    /** For every output pixel (row-major), where an ideal pinhole camera would have imaged its ray. */
    private float[] undistortAll(int w, int h) {
        float[] pts = new float[2 * w * h];
        for (int v = 0, i = 0; v < h; v++) {
            for (int u = 0; u < w; u++, i += 2) {
                pts[i] = u;
                pts[i + 1] = v;
            }
        }
        Mat src = new Mat(w * h, 1, CvType.CV_32FC2);
        src.put(0, 0, pts);
        Mat dst = new Mat();
        Mat k = intrinsics.cameraMatrix();
        Mat d = intrinsics.distortionCoefficients();
        Calib3d.undistortPointsIter(src, dst, k, d, new Mat(), k,
                new TermCriteria(TermCriteria.COUNT + TermCriteria.EPS, 100, 1e-6));
        float[] out = new float[2 * w * h];
        dst.get(0, 0, out);
        src.release();
        dst.release();
        k.release();
        d.release();
        return out;
    }

    public CameraIntrinsics intrinsics() {
        return intrinsics;
    }

    public SynthScene scene() {
        return scene;
    }

    public RenderSettings settings() {
        return settings;
    }

    /**
     * Renders one frame.
     *
     * @param index        the frame's 0-based index (also seeds its noise)
     * @param timeMs       its timestamp, ms
     * @param cameraInWorld T_WC: the camera centre in world (E, N, H metres) and the rotation of
     *                     camera-frame vectors (OpenCV axes) into world
     * @param label        a note for the frame, may be empty
     */
    public SyntheticFrame render(int index, long timeMs, Pose cameraInWorld, String label) {
        return render(index, timeMs, cameraInWorld, List.of(), label);
    }

    /**
     * Renders one frame with motion blur: the optical images at the {@code exposure} poses (the
     * camera's poses while the shutter is open) are averaged before blur and noise. The ground truth
     * is {@code cameraInWorld}'s. With no exposure poses this is {@link #render(int, long, Pose, String)}.
     */
    public SyntheticFrame render(int index, long timeMs, Pose cameraInWorld, List<Pose> exposure, String label) {
        List<MarkerTruth> truths = new ArrayList<>();
        Mat out = optical(cameraInWorld, truths);
        if (!exposure.isEmpty()) {
            Mat acc = new Mat();
            out.convertTo(acc, CvType.CV_32FC3);
            out.release();
            for (Pose p : exposure) {
                Mat img = optical(p, new ArrayList<>());
                Imgproc.accumulate(img, acc);
                img.release();
            }
            out = new Mat();
            acc.convertTo(out, CvType.CV_8UC3, 1.0 / (exposure.size() + 1));
            acc.release();
        }
        if (settings.unevenLight() > 0) {
            Mat f = new Mat();
            out.convertTo(f, CvType.CV_32FC3);
            Core.multiply(f, vignette(), f);
            f.convertTo(out, CvType.CV_8UC3);
            f.release();
        }
        if (settings.blurSigmaPx() > 0) {
            Imgproc.GaussianBlur(out, out, new Size(0, 0), settings.blurSigmaPx());
        }
        if (settings.noiseSigma() > 0) {
            addNoise(out, settings.noiseSigma(), settings.seed() * 1_000_003L + index);
        }
        List<Integer> visible = truths.stream().filter(MarkerTruth::inFrame).map(MarkerTruth::markerId).toList();
        TrackedPose truth = new TrackedPose(index, timeMs, true, cameraInWorld, visible);
        return new SyntheticFrame(new Frame(index, timeMs, out), truth, truths, label);
    }

    /** The image through the lens at one pose, before blur and noise; the markers' truth is added to {@code truths}. */
    private Mat optical(Pose cameraInWorld, List<MarkerTruth> truths) {
        Vec3 c = cameraInWorld.position();
        Matrix3d rWc = new Matrix3d().set(cameraInWorld.rotation().toJoml());
        Matrix3d rCw = new Matrix3d(rWc).transpose();

        Mat canvas = background(c, rWc);

        List<MarkerEntry> order = new ArrayList<>(scene.library().markers());
        order.sort(Comparator.comparingDouble((MarkerEntry m) -> -m.location().distance(c)));
        for (MarkerEntry m : order) {
            MarkerTruth t = drawMarker(canvas, m, c, rCw);
            if (t != null) {
                truths.add(t);
            }
        }
        truths.sort(Comparator.comparingInt(MarkerTruth::markerId));

        if (!distort) {
            return canvas;
        }
        Mat out = new Mat();
        Imgproc.remap(canvas, out, mapX, mapY, Imgproc.INTER_LINEAR, Core.BORDER_REPLICATE);
        canvas.release();
        return out;
    }

    // ---------------------------------------------------------------------------------------------

    private Mat background(Vec3 c, Matrix3d rWc) {
        int n = scene.surfaces().size();
        // per surface: coefficients of n.d, u.d, v.d as functions of (rx, ry): a*rx + b*ry + e
        double[][] nd = new double[n][];
        double[][] ud = new double[n][];
        double[][] vd = new double[n][];
        double[] num = new double[n];
        double[] u0 = new double[n];
        double[] v0 = new double[n];
        double[] band = new double[n];
        Vec3 c0 = new Vec3(rWc.m00(), rWc.m01(), rWc.m02());
        Vec3 c1 = new Vec3(rWc.m10(), rWc.m11(), rWc.m12());
        Vec3 c2 = new Vec3(rWc.m20(), rWc.m21(), rWc.m22());
        for (int s = 0; s < n; s++) {
            Surface f = scene.surfaces().get(s);
            Vec3 rel = c.minus(f.point());
            Vec3 va = f.vAxis();
            nd[s] = new double[] {f.normal().dot(c0), f.normal().dot(c1), f.normal().dot(c2)};
            ud[s] = new double[] {f.uAxis().dot(c0), f.uAxis().dot(c1), f.uAxis().dot(c2)};
            vd[s] = new double[] {va.dot(c0), va.dot(c1), va.dot(c2)};
            num[s] = -f.normal().dot(rel);
            u0[s] = f.uAxis().dot(rel);
            v0[s] = va.dot(rel);
            band[s] = f.kind().ordinal() * (double) TILE;
        }
        float[] mx = new float[canvasW * canvasH];
        float[] my = new float[canvasW * canvasH];
        for (int y = 0, i = 0; y < canvasH; y++) {
            double ry = rayY[y];
            for (int x = 0; x < canvasW; x++, i++) {
                double rx = rayX[x];
                double best = Double.POSITIVE_INFINITY;
                int hit = -1;
                for (int s = 0; s < n; s++) {
                    double den = nd[s][0] * rx + nd[s][1] * ry + nd[s][2];
                    if (den == 0) {
                        continue;
                    }
                    double t = num[s] / den;
                    if (t > 1e-6 && t < best) {
                        best = t;
                        hit = s;
                    }
                }
                if (hit < 0 || best > 200) {
                    mx[i] = -10;
                    my[i] = -10;
                    continue;
                }
                double u = u0[hit] + best * (ud[hit][0] * rx + ud[hit][1] * ry + ud[hit][2]);
                double v = v0[hit] + best * (vd[hit][0] * rx + vd[hit][1] * ry + vd[hit][2]);
                double tx = wrap(u * TEXELS_PER_METRE);
                double ty = wrap(-v * TEXELS_PER_METRE);
                mx[i] = (float) (tx + band[hit]);
                my[i] = (float) ty;
            }
        }
        Mat fx = new Mat(canvasH, canvasW, CvType.CV_32FC1);
        Mat fy = new Mat(canvasH, canvasW, CvType.CV_32FC1);
        fx.put(0, 0, mx);
        fy.put(0, 0, my);
        Mat canvas = new Mat();
        Imgproc.remap(atlas, canvas, fx, fy, Imgproc.INTER_LINEAR, Core.BORDER_CONSTANT, new Scalar(90, 90, 90));
        fx.release();
        fy.release();
        return canvas;
    }

    private static double wrap(double t) {
        double r = t % TILE;
        return r < 0 ? r + TILE : r;
    }

    private MarkerTruth drawMarker(Mat canvas, MarkerEntry m, Vec3 c, Matrix3d rCw) {
        Vec3 toCamera = c.minus(m.location());
        if (m.normal().dot(toCamera) <= 0) {
            return null; // seen from behind
        }
        Vec3 x = m.right();
        Vec3 y = m.up();
        Vec3 rel = m.location().minus(c); // small: world coordinates cancel here, in double
        Matrix3d rWm = new Matrix3d(x.x(), x.y(), x.z(), y.x(), y.y(), y.z(),
                m.normal().x(), m.normal().y(), m.normal().z());
        Matrix3d rCm = new Matrix3d(rCw).mul(rWm);
        org.joml.Vector3d tCm = rCw.transform(rel.toJoml(), new org.joml.Vector3d());

        double h = m.sideMetres() / 2;
        double cellPx = cellSizeFor(m, rCm, tCm);
        MarkerImage img = markerImage(m.markerId(), cellPx);
        int total = img.image().cols();
        double outer = h * total / (total - 2.0 * img.marginPx());
        double[][] quad = {{-outer, outer}, {outer, outer}, {outer, -outer}, {-outer, -outer}};
        double[] px = new double[8];
        for (int i = 0; i < 4; i++) {
            org.joml.Vector3d p = rCm.transform(new org.joml.Vector3d(quad[i][0], quad[i][1], 0)).add(tCm);
            if (p.z < 0.02) {
                return null; // partly behind the camera: not rendered
            }
            px[2 * i] = intrinsics.fx() * p.x / p.z + intrinsics.cx() + padLeft;
            px[2 * i + 1] = intrinsics.fy() * p.y / p.z + intrinsics.cy() + padTop;
        }
        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            minX = Math.min(minX, px[2 * i]);
            maxX = Math.max(maxX, px[2 * i]);
            minY = Math.min(minY, px[2 * i + 1]);
            maxY = Math.max(maxY, px[2 * i + 1]);
        }
        int bx0 = (int) Math.max(0, Math.floor(minX) - 1);
        int by0 = (int) Math.max(0, Math.floor(minY) - 1);
        int bx1 = (int) Math.min(canvasW, Math.ceil(maxX) + 2);
        int by1 = (int) Math.min(canvasH, Math.ceil(maxY) + 2);
        MarkerTruth truth = truthOf(m, rCm, tCm, h);
        if (bx1 <= bx0 || by1 <= by0) {
            return truth; // wholly outside the canvas: nothing to draw
        }
        int k = settings.supersampling();
        int bw = bx1 - bx0;
        int bh = by1 - by0;
        double[] dst = new double[8];
        for (int i = 0; i < 4; i++) {
            dst[2 * i] = (px[2 * i] - bx0 + 0.5) * k - 0.5;
            dst[2 * i + 1] = (px[2 * i + 1] - by0 + 0.5) * k - 0.5;
        }
        double e = total - 0.5;
        MatOfPoint2f srcPts = new MatOfPoint2f(new Point(-0.5, -0.5), new Point(e, -0.5), new Point(e, e),
                new Point(-0.5, e));
        MatOfPoint2f dstPts = new MatOfPoint2f(new Point(dst[0], dst[1]), new Point(dst[2], dst[3]),
                new Point(dst[4], dst[5]), new Point(dst[6], dst[7]));
        Mat hm = Imgproc.getPerspectiveTransform(srcPts, dstPts);
        Size hiSize = new Size((double) bw * k, (double) bh * k);
        Mat hi = new Mat();
        Imgproc.warpPerspective(img.image(), hi, hm, hiSize, Imgproc.INTER_LINEAR, Core.BORDER_CONSTANT, new Scalar(0));
        Mat white = new Mat(img.image().size(), CvType.CV_8UC1, new Scalar(255));
        Mat hiMask = new Mat();
        Imgproc.warpPerspective(white, hiMask, hm, hiSize, Imgproc.INTER_LINEAR, Core.BORDER_CONSTANT, new Scalar(0));
        Mat lo = new Mat();
        Mat loMask = new Mat();
        Mat hiF = new Mat();
        Mat hiMaskF = new Mat();
        hi.convertTo(hiF, CvType.CV_32F);
        hiMask.convertTo(hiMaskF, CvType.CV_32F, 1 / 255.0);
        Imgproc.resize(hiF, lo, new Size(bw, bh), 0, 0, Imgproc.INTER_AREA);
        Imgproc.resize(hiMaskF, loMask, new Size(bw, bh), 0, 0, Imgproc.INTER_AREA);
        // colour of the print: black..white levels; lo holds coverage-weighted source values (0..255)
        Mat printed = new Mat();
        double scale = (settings.whiteLevel() - settings.blackLevel()) / 255.0;
        Core.addWeighted(lo, scale, loMask, settings.blackLevel(), 0, printed);
        if (settings.unevenLight() > 0) {
            Mat gain = lightAcross(m.markerId(), hm, bw, bh, total, k);
            Core.multiply(printed, gain, printed);
            gain.release();
        }
        Mat roi = canvas.submat(new Rect(bx0, by0, bw, bh));
        Mat roiF = new Mat();
        roi.convertTo(roiF, CvType.CV_32FC3);
        Mat printed3 = new Mat();
        Mat mask3 = new Mat();
        Imgproc.cvtColor(printed, printed3, Imgproc.COLOR_GRAY2BGR);
        Imgproc.cvtColor(loMask, mask3, Imgproc.COLOR_GRAY2BGR);
        // out = bg * (1 - a) + printed, printed already weighted by a
        Mat keep = new Mat();
        Core.subtract(new Mat(mask3.size(), mask3.type(), new Scalar(1, 1, 1)), mask3, keep);
        Core.multiply(roiF, keep, roiF);
        Core.add(roiF, printed3, roiF);
        roiF.convertTo(roi, CvType.CV_8UC3);
        for (Mat t : new Mat[] {srcPts, dstPts, hm, hi, white, hiMask, lo, loMask, hiF, hiMaskF, printed, roi, roiF,
                printed3, mask3, keep}) {
            t.release();
        }
        return truth;
    }

    /**
     * The light on a marker: a linear ramp across the marker (in its own plane) of plus or minus half
     * of {@link RenderSettings#unevenLight()}, in a direction fixed per marker id and seed. Sampled at
     * the low-resolution pixels of the marker's box through the inverse of its homography.
     */
    private Mat lightAcross(int markerId, Mat hiFromSource, int bw, int bh, int sourceSize, int k) {
        long h = (settings.seed() * 0x9E3779B97F4A7C15L) ^ (markerId * 0xC2B2AE3D27D4EB4FL);
        double angle = ((h >>> 11) & 0xFFFF) / 65536.0 * 2 * Math.PI;
        double dx = Math.cos(angle);
        double dy = Math.sin(angle);
        double half = settings.unevenLight() / 2;
        Mat inv = hiFromSource.inv();
        double[] hi = new double[9];
        inv.get(0, 0, hi);
        inv.release();
        float[] g = new float[bw * bh];
        double c = (sourceSize - 1) / 2.0;
        for (int y = 0, i = 0; y < bh; y++) {
            double vy = (y + 0.5) * k - 0.5;
            for (int x = 0; x < bw; x++, i++) {
                double vx = (x + 0.5) * k - 0.5;
                double w = hi[6] * vx + hi[7] * vy + hi[8];
                double sx = (hi[0] * vx + hi[1] * vy + hi[2]) / w;
                double sy = (hi[3] * vx + hi[4] * vy + hi[5]) / w;
                double t = ((sx - c) * dx + (sy - c) * dy) / c; // -1..1 across the marker
                g[i] = (float) (1 + half * Math.max(-1.5, Math.min(1.5, t)));
            }
        }
        Mat gain = new Mat(bh, bw, CvType.CV_32FC1);
        gain.put(0, 0, g);
        return gain;
    }

    /** The frame's vignetting gain (1 at the centre, 1 - unevenLight at the corners), made once. */
    private Mat vignette() {
        if (vignette == null) {
            int w = intrinsics.width();
            int h = intrinsics.height();
            double r2max = Math.pow(w / 2.0, 2) + Math.pow(h / 2.0, 2);
            float[] g = new float[w * h * 3];
            for (int y = 0, i = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    double r2 = Math.pow(x - intrinsics.cx(), 2) + Math.pow(y - intrinsics.cy(), 2);
                    float v = (float) (1 - settings.unevenLight() * Math.min(1, r2 / r2max));
                    g[i++] = v;
                    g[i++] = v;
                    g[i++] = v;
                }
            }
            vignette = new Mat(h, w, CvType.CV_32FC3);
            vignette.put(0, 0, g);
        }
        return vignette;
    }

    /** The size of a marker cell in supersampled pixels at this pose (largest over the square). */
    private double cellSizeFor(MarkerEntry m, Matrix3d rCm, org.joml.Vector3d tCm) {
        double h = m.sideMetres() / 2;
        double zMin = Double.MAX_VALUE;
        for (double[] q : new double[][] {{-h, h}, {h, h}, {h, -h}, {-h, -h}}) {
            zMin = Math.min(zMin, rCm.transform(new org.joml.Vector3d(q[0], q[1], 0)).add(tCm).z);
        }
        double side = Math.max(intrinsics.fx(), intrinsics.fy()) * m.sideMetres() / Math.max(zMin, 0.02);
        return side / bitsPerSide * settings.supersampling();
    }

    /** OpenCV's marker image with its white margin, at a cell size not smaller than asked (a power of two). */
    private MarkerImage markerImage(int id, double cellPx) {
        int cell = 4;
        while (cell < cellPx && cell < MAX_CELL_PX) {
            cell *= 2;
        }
        final int cellPxChosen = cell;
        long key = ((long) id << 8) | cell;
        return markerImages.computeIfAbsent(key, kk -> {
            int side = bitsPerSide * cellPxChosen;
            Mat marker = new Mat();
            Objdetect.generateImageMarker(dictionary, id, side, marker, 1);
            int margin = (int) Math.round(settings.marginFraction() * side);
            Mat withMargin = new Mat();
            Core.copyMakeBorder(marker, withMargin, margin, margin, margin, margin, Core.BORDER_CONSTANT,
                    new Scalar(255));
            marker.release();
            return new MarkerImage(withMargin, margin);
        });
    }

    private MarkerTruth truthOf(MarkerEntry m, Matrix3d rCm, org.joml.Vector3d tCm, double h) {
        MatOfPoint3f obj = new MatOfPoint3f(new Point3(-h, h, 0), new Point3(h, h, 0), new Point3(h, -h, 0),
                new Point3(-h, -h, 0));
        Mat rm = new Mat(3, 3, CvType.CV_64F);
        rm.put(0, 0, rCm.m00(), rCm.m10(), rCm.m20(), rCm.m01(), rCm.m11(), rCm.m21(), rCm.m02(), rCm.m12(), rCm.m22());
        Mat rvec = new Mat();
        Calib3d.Rodrigues(rm, rvec);
        Mat tvec = new Mat(3, 1, CvType.CV_64F);
        tvec.put(0, 0, tCm.x, tCm.y, tCm.z);
        Mat k = intrinsics.cameraMatrix();
        MatOfDouble d = distort ? new MatOfDouble(intrinsics.distortion()) : new MatOfDouble();
        MatOfPoint2f img = new MatOfPoint2f();
        Calib3d.projectPoints(obj, rvec, tvec, k, d, img);
        Point[] p = img.toArray();
        double[] corners = new double[8];
        boolean inFrame = true;
        for (int i = 0; i < 4; i++) {
            corners[2 * i] = p[i].x;
            corners[2 * i + 1] = p[i].y;
            inFrame &= p[i].x >= -0.5 && p[i].y >= -0.5 && p[i].x <= intrinsics.width() - 0.5
                    && p[i].y <= intrinsics.height() - 0.5;
        }
        for (Mat t : new Mat[] {obj, rm, rvec, tvec, k, d, img}) {
            t.release();
        }
        Quaterniond q = new Quaterniond().setFromNormalized(rCm);
        Pose cm = new Pose(new Vec3(tCm.x, tCm.y, tCm.z), Quat.of(q));
        return new MarkerTruth(m.markerId(), corners, cm, tCm.length(), inFrame);
    }

    /**
     * Adds Gaussian noise from OpenCV's random generator (thread-local in OpenCV 4), seeded per frame
     * so the same frame always gets the same noise.
     */
    private static void addNoise(Mat img, double sigma, long seed) {
        Core.setRNGSeed((int) (seed ^ (seed >>> 32)));
        Mat nm = new Mat(img.rows(), img.cols(), CvType.CV_16SC(img.channels()));
        Core.randn(nm, 0, sigma);
        // 8-bit plus signed 16-bit, saturated straight back to 8 bits
        Core.add(img, nm, img, new Mat(), CvType.CV_8U);
        nm.release();
    }

    @Override
    public void close() {
        atlas.release();
        if (mapX != null) {
            mapX.release();
            mapY.release();
        }
        markerImages.values().forEach(mi -> mi.image().release());
        if (vignette != null) {
            vignette.release();
        }
        markerImages.clear();
    }
}
