package org.indoorar.tracking.synth;

/**
 * How synthetic frames are made, with the defaults of the corridor recording.
 *
 * @param blurSigmaPx        Gaussian blur of the whole frame, pixels (0: none); default 0.7
 * @param noiseSigma         Gaussian noise per channel, grey levels (0: none); default 3
 * @param supersampling      markers are rendered at this many samples per pixel per axis and averaged
 *                           (anti-aliasing by exact area coverage); default 4
 * @param marginFraction     white margin around each marker's black square, as a fraction of the
 *                           square's side, on each side; default 0.25
 * @param lensDistortion     apply the intrinsics' distortion coefficients (otherwise an ideal pinhole)
 * @param clutter            posters, notes, cables and door frames on the walls
 * @param blackLevel         grey level of the marker's black, default 30
 * @param whiteLevel         grey level of the marker's white, default 215
 * @param seed               seed of the textures, clutter and noise: the same seed gives the same video
 * @param exposureMs         motion blur: the shutter stays open this long, centred on the frame's time
 *                           (0: an instant, no motion blur; the default); the ground truth is the pose at
 *                           the frame's time. Applies to {@link SyntheticVideo}, which knows the path.
 * @param exposureSamples    motion blur: poses averaged over the exposure (odd, 3..31; default 7)
 * @param unevenLight        uneven illumination, 0..0.5 (0: uniform, the default): the frame darkens
 *                           toward its corners by this share (vignetting) and the light on each marker
 *                           varies linearly across it by plus or minus half of it, in a direction fixed
 *                           per marker (as a lamp to one side would light it)
 */
public record RenderSettings(double blurSigmaPx, double noiseSigma, int supersampling, double marginFraction,
                             boolean lensDistortion, boolean clutter, int blackLevel, int whiteLevel, long seed,
                             double exposureMs, int exposureSamples, double unevenLight) {

    public static final RenderSettings DEFAULT = new RenderSettings(0.7, 3, 4, 0.25, true, true, 30, 215, 1);

    /** No blur, no noise: for tests of geometry. */
    public static final RenderSettings CLEAN = new RenderSettings(0, 0, 4, 0.25, true, true, 30, 215, 1);

    /** Settings without motion blur. */
    public RenderSettings(double blurSigmaPx, double noiseSigma, int supersampling, double marginFraction,
                          boolean lensDistortion, boolean clutter, int blackLevel, int whiteLevel, long seed) {
        this(blurSigmaPx, noiseSigma, supersampling, marginFraction, lensDistortion, clutter, blackLevel, whiteLevel,
                seed, 0, 7, 0);
    }

    public RenderSettings {
        if (blurSigmaPx < 0 || noiseSigma < 0 || !Double.isFinite(blurSigmaPx) || !Double.isFinite(noiseSigma)) {
            throw new IllegalArgumentException("blur and noise must be 0 or more");
        }
        if (supersampling < 1 || supersampling > 8) {
            throw new IllegalArgumentException("supersampling must be 1..8, got " + supersampling);
        }
        if (!(marginFraction >= 0) || marginFraction > 2) {
            throw new IllegalArgumentException("margin fraction must be 0..2, got " + marginFraction);
        }
        if (blackLevel < 0 || whiteLevel > 255 || blackLevel >= whiteLevel) {
            throw new IllegalArgumentException("need 0 <= blackLevel < whiteLevel <= 255");
        }
        if (!(exposureMs >= 0) || !Double.isFinite(exposureMs)) {
            throw new IllegalArgumentException("exposure must be 0 or more milliseconds, got " + exposureMs);
        }
        if (exposureSamples < 3 || exposureSamples > 31 || exposureSamples % 2 == 0) {
            throw new IllegalArgumentException("exposure samples must be odd, 3..31, got " + exposureSamples);
        }
        if (!(unevenLight >= 0) || unevenLight > 0.5) {
            throw new IllegalArgumentException("uneven light must be 0..0.5, got " + unevenLight);
        }
    }

    /** Uneven illumination of the given strength (0..0.5). */
    public RenderSettings withUnevenLight(double strength) {
        return new RenderSettings(blurSigmaPx, noiseSigma, supersampling, marginFraction, lensDistortion, clutter,
                blackLevel, whiteLevel, seed, exposureMs, exposureSamples, strength);
    }

    /** Motion blur: the shutter open {@code ms} milliseconds, {@code samples} poses averaged. */
    public RenderSettings withExposure(double ms, int samples) {
        return new RenderSettings(blurSigmaPx, noiseSigma, supersampling, marginFraction, lensDistortion, clutter,
                blackLevel, whiteLevel, seed, ms, samples, unevenLight);
    }

    public RenderSettings withBlur(double sigma) {
        return new RenderSettings(sigma, noiseSigma, supersampling, marginFraction, lensDistortion, clutter, blackLevel,
                whiteLevel, seed, exposureMs, exposureSamples, unevenLight);
    }

    public RenderSettings withNoise(double sigma) {
        return new RenderSettings(blurSigmaPx, sigma, supersampling, marginFraction, lensDistortion, clutter, blackLevel,
                whiteLevel, seed, exposureMs, exposureSamples, unevenLight);
    }

    public RenderSettings withLensDistortion(boolean on) {
        return new RenderSettings(blurSigmaPx, noiseSigma, supersampling, marginFraction, on, clutter, blackLevel,
                whiteLevel, seed, exposureMs, exposureSamples, unevenLight);
    }

    public RenderSettings withClutter(boolean on) {
        return new RenderSettings(blurSigmaPx, noiseSigma, supersampling, marginFraction, lensDistortion, on, blackLevel,
                whiteLevel, seed, exposureMs, exposureSamples, unevenLight);
    }

    public RenderSettings withSeed(long s) {
        return new RenderSettings(blurSigmaPx, noiseSigma, supersampling, marginFraction, lensDistortion, clutter,
                blackLevel, whiteLevel, s, exposureMs, exposureSamples, unevenLight);
    }
}
