package org.indoorar.tracking.video;

import java.time.Duration;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A live camera by index through OpenCV's V4L2 backend, with a chosen resolution and frame rate.
 *
 * <p>The camera is asked for {@link Settings#width()} x {@link Settings#height()} at
 * {@link Settings#fps()} in MJPEG (what USB cameras deliver fast); what it grants may differ and is
 * what {@link #width()}, {@link #height()} and {@link #fps()} report (logged when different).
 *
 * <p>A camera that disappears mid-run (unplugged, driver reset) is reported to the event listener
 * ({@link Event.Kind#LOST}) and reopened every {@link Settings#reopenInterval()} until it is back
 * ({@link Event.Kind#REOPENED}); {@link #next()} blocks meanwhile, and frame indices continue. It
 * gives up with a {@link VideoException} only after {@link Settings#giveUpAfter()}, when one is set.
 * {@link #close()} from another thread ends a blocked {@link #next()} with an empty result.
 *
 * <p>Timestamps: milliseconds since {@link #open()} on the JVM's monotonic clock, taken when the
 * frame is grabbed.
 */
public final class CameraSource implements VideoSource {

    private static final Logger LOG = LoggerFactory.getLogger(CameraSource.class);

    /**
     * What to ask the camera for.
     *
     * @param index          the camera index (V4L2: /dev/video{index})
     * @param width          requested frame width, pixels (0: the camera's default)
     * @param height         requested frame height, pixels (0: the camera's default)
     * @param fps            requested frame rate (0: the camera's default)
     * @param reopenInterval pause between attempts to reopen a lost camera
     * @param giveUpAfter    how long a lost camera may stay away before {@link #next()} fails; null: never
     */
    public record Settings(int index, int width, int height, double fps, Duration reopenInterval,
                           Duration giveUpAfter) {
        public Settings {
            if (index < 0) {
                throw new IllegalArgumentException("camera index must be 0 or more, got " + index);
            }
            if (width < 0 || height < 0 || fps < 0 || !Double.isFinite(fps)) {
                throw new IllegalArgumentException("resolution and fps must not be negative");
            }
            Objects.requireNonNull(reopenInterval, "reopenInterval");
        }

        /** The camera's defaults, reopened every 500 ms, never given up. */
        public static Settings of(int index) {
            return new Settings(index, 0, 0, 0, Duration.ofMillis(500), null);
        }

        public Settings withResolution(int w, int h) {
            return new Settings(index, w, h, fps, reopenInterval, giveUpAfter);
        }

        public Settings withFps(double f) {
            return new Settings(index, width, height, f, reopenInterval, giveUpAfter);
        }

        public Settings withReopen(Duration interval, Duration giveUp) {
            return new Settings(index, width, height, fps, interval, giveUp);
        }
    }

    /** Something that happened to the camera, for the user interface or the log. */
    public record Event(Kind kind, String message) {
        public enum Kind { LOST, REOPENED }
    }

    /** Opens the capture device; a seam so a vanishing device can be tested without hardware. */
    @FunctionalInterface
    interface Device {
        VideoCapture open(Settings settings);
    }

    private final Settings settings;
    private final Device device;
    private final Consumer<Event> listener;
    private VideoCapture capture;
    private long startNanos;
    private long lastMs;
    private int nextIndex;
    private int width;
    private int height;
    private double fps;
    private int reopenCount;
    private volatile boolean closed;
    private volatile boolean opened;

    /** A V4L2 camera; events go to the log only. */
    public CameraSource(Settings settings) {
        this(settings, e -> { });
    }

    /** A V4L2 camera; {@code listener} hears of losses and reopenings (on the capture thread). */
    public CameraSource(Settings settings, Consumer<Event> listener) {
        this(settings, CameraSource::openV4l2, listener);
    }

    CameraSource(Settings settings, Device device, Consumer<Event> listener) {
        this.settings = Objects.requireNonNull(settings, "settings");
        this.device = device;
        this.listener = Objects.requireNonNull(listener, "listener");
    }

    private static VideoCapture openV4l2(Settings s) {
        VideoCapture c = new VideoCapture();
        if (!c.open(s.index(), Videoio.CAP_V4L2)) {
            return c;
        }
        c.set(Videoio.CAP_PROP_FOURCC, org.opencv.videoio.VideoWriter.fourcc('M', 'J', 'P', 'G'));
        if (s.width() > 0 && s.height() > 0) {
            c.set(Videoio.CAP_PROP_FRAME_WIDTH, s.width());
            c.set(Videoio.CAP_PROP_FRAME_HEIGHT, s.height());
        }
        if (s.fps() > 0) {
            c.set(Videoio.CAP_PROP_FPS, s.fps());
        }
        return c;
    }

    @Override
    public void open() {
        OpenCvNatives.load();
        VideoCapture c = device.open(settings);
        if (!c.isOpened()) {
            c.release();
            throw new VideoException("camera " + settings.index() + " cannot be opened through V4L2 (no /dev/video"
                    + settings.index() + ", or it is busy or not a capture device)");
        }
        capture = c;
        width = (int) Math.round(c.get(Videoio.CAP_PROP_FRAME_WIDTH));
        height = (int) Math.round(c.get(Videoio.CAP_PROP_FRAME_HEIGHT));
        fps = c.get(Videoio.CAP_PROP_FPS);
        if ((settings.width() > 0 && settings.width() != width) || (settings.height() > 0 && settings.height() != height)
                || (settings.fps() > 0 && Math.abs(settings.fps() - fps) > 0.5)) {
            LOG.warn("camera {}: asked for {}x{} at {} fps, it gives {}x{} at {} fps", settings.index(),
                    settings.width(), settings.height(), fmt(settings.fps()), width, height, fmt(fps));
        }
        startNanos = System.nanoTime();
        lastMs = 0;
        nextIndex = 0;
        opened = true;
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.1f", v);
    }

    @Override
    public Optional<Frame> next() {
        if (!opened) {
            throw new IllegalStateException("camera " + settings.index() + " is not open");
        }
        while (!closed) {
            Mat m = new Mat();
            boolean ok;
            synchronized (this) {
                ok = !closed && capture != null && capture.read(m);
            }
            if (ok && !m.empty()) {
                if (m.cols() != width || m.rows() != height) {
                    width = m.cols();
                    height = m.rows();
                }
                long ms = Math.max(lastMs, (System.nanoTime() - startNanos) / 1_000_000L);
                lastMs = ms;
                return Optional.of(new Frame(nextIndex++, ms, m));
            }
            m.release();
            if (closed) {
                break;
            }
            reconnect();
        }
        return Optional.empty();
    }

    private void reconnect() {
        String lost = "camera " + settings.index() + " stopped delivering frames after frame " + (nextIndex - 1)
                + "; reopening every " + settings.reopenInterval().toMillis() + " ms";
        LOG.warn(lost);
        listener.accept(new Event(Event.Kind.LOST, lost));
        synchronized (this) {
            if (capture != null) {
                capture.release();
                capture = null;
            }
        }
        long since = System.nanoTime();
        while (!closed) {
            if (settings.giveUpAfter() != null
                    && System.nanoTime() - since > settings.giveUpAfter().toNanos()) {
                throw new VideoException("camera " + settings.index() + " is lost and did not come back within "
                        + settings.giveUpAfter().toMillis() + " ms");
            }
            try {
                Thread.sleep(settings.reopenInterval().toMillis());
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new VideoException("interrupted while reopening camera " + settings.index(), e);
            }
            VideoCapture c = device.open(settings);
            if (c.isOpened()) {
                synchronized (this) {
                    if (closed) {
                        c.release();
                        return;
                    }
                    capture = c;
                }
                reopenCount++;
                String back = "camera " + settings.index() + " is back (reopened " + reopenCount + " time"
                        + (reopenCount == 1 ? "" : "s") + ")";
                LOG.info(back);
                listener.accept(new Event(Event.Kind.REOPENED, back));
                return;
            }
            c.release();
        }
    }

    /** A resolution and frame rate a camera delivers. */
    public record Mode(int width, int height, double fps) {
    }

    /** Common webcam resolutions, smallest first, for {@link #probeModes(int, List)}. */
    public static final List<Mode> COMMON_MODES = List.of(new Mode(320, 240, 30), new Mode(640, 480, 30),
            new Mode(800, 600, 30), new Mode(1280, 720, 30), new Mode(1280, 960, 30), new Mode(1920, 1080, 30),
            new Mode(640, 480, 60), new Mode(1280, 720, 60));

    /**
     * The modes camera {@code index} really delivers among {@code candidates}: each is asked for and
     * what the camera grants is read back (OpenCV cannot list a V4L2 device's modes), so the user can
     * pick a combination the hardware offers. Distinct granted modes, in the order first granted.
     *
     * @throws VideoException when the camera cannot be opened at all
     */
    public static List<Mode> probeModes(int index, List<Mode> candidates) {
        OpenCvNatives.load();
        List<Mode> out = new java.util.ArrayList<>();
        for (Mode m : candidates) {
            VideoCapture c = openV4l2(Settings.of(index).withResolution(m.width(), m.height()).withFps(m.fps()));
            try {
                if (!c.isOpened()) {
                    throw new VideoException("camera " + index + " cannot be opened through V4L2 (no /dev/video" + index
                            + ", or it is busy or not a capture device)");
                }
                Mode got = new Mode((int) Math.round(c.get(Videoio.CAP_PROP_FRAME_WIDTH)),
                        (int) Math.round(c.get(Videoio.CAP_PROP_FRAME_HEIGHT)),
                        Math.round(c.get(Videoio.CAP_PROP_FPS) * 10) / 10.0);
                if (!out.contains(got)) {
                    out.add(got);
                }
            } finally {
                c.release();
            }
        }
        return out;
    }

    /** How many times the camera was lost and reopened. */
    public int reopenCount() {
        return reopenCount;
    }

    @Override
    public int width() {
        return width;
    }

    @Override
    public int height() {
        return height;
    }

    @Override
    public double fps() {
        return fps;
    }

    @Override
    public String describe() {
        return "camera " + settings.index();
    }

    @Override
    public void close() {
        closed = true;
        synchronized (this) {
            if (capture != null) {
                capture.release();
                capture = null;
            }
        }
    }
}
