package org.indoorar.tracking.session;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.FileSystemException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.error.InputException;
import org.indoorar.common.pose.PoseCsvWriter;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.PreviewPainter;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * A session's outputs while it runs: the preview video and the pose recorders (the pose CSV among
 * them), each writing to a temporary file beside its target. {@link #commit()} moves them into
 * place; {@link #abort()} deletes them and leaves the targets as they were. Used on the worker
 * thread only.
 */
final class Recording {

    private static final Logger LOG = LoggerFactory.getLogger(Recording.class);

    private final MjpegAviWriter preview;
    private final Path previewPath;
    private final PreviewPainter painter;
    private final List<PoseRecorder> recorders;
    private boolean done;

    private Recording(MjpegAviWriter preview, Path previewPath, PreviewPainter painter, List<PoseRecorder> recorders) {
        this.preview = preview;
        this.previewPath = previewPath;
        this.painter = painter;
        this.recorders = recorders;
    }

    /**
     * Opens every output (temporary files only).
     *
     * @throws InputException naming the output that cannot be written; nothing is left behind
     */
    static Recording open(SessionOptions o, SessionInfo info) {
        List<PoseRecorder> opened = new ArrayList<>();
        MjpegAviWriter preview = null;
        List<PoseRecorder> all = new ArrayList<>();
        if (o.poseCsv() != null) {
            all.add(new CsvRecorder(o.poseCsv()));
        }
        all.addAll(o.recorders());
        try {
            for (PoseRecorder r : all) {
                try {
                    r.open(info);
                } catch (IOException e) {
                    throw cannotWrite(r.target(), e);
                }
                opened.add(r);
            }
            PreviewPainter painter = null;
            if (o.preview() != null) {
                double fps = info.fps() > 0 ? info.fps() : o.previewFps();
                preview = new MjpegAviWriter(o.preview(), info.width(), info.height(), fps); // VideoException names it
                Map<Integer, Double> sides = new HashMap<>();
                for (MarkerEntry m : info.library().markers()) {
                    sides.put(m.markerId(), m.sideMetres());
                }
                painter = new PreviewPainter(info.intrinsics(), sides);
            }
            return new Recording(preview, o.preview(), painter, List.copyOf(opened));
        } catch (RuntimeException e) {
            for (PoseRecorder r : opened) {
                abortQuietly(r);
            }
            if (preview != null) {
                preview.abort();
            }
            throw e;
        }
    }

    /** Writes one frame's preview and pose row. */
    void write(Frame frame, FrameResult r) {
        if (preview != null) {
            Mat img = frame.image();
            Mat bgr = new Mat();
            try {
                if (img.channels() == 1) {
                    Imgproc.cvtColor(img, bgr, Imgproc.COLOR_GRAY2BGR);
                } else {
                    img.copyTo(bgr);
                }
                painter.paint(bgr, r);
                preview.write(bgr);
            } finally {
                bgr.release();
            }
        }
        for (PoseRecorder rec : recorders) {
            rec.write(r.pose());
        }
    }

    /**
     * Moves every output into place, the preview first, then the recorders in order; when one
     * cannot be written, those not yet in place are discarded.
     *
     * @return the files written
     * @throws InputException naming the output that could not be written
     */
    List<Path> commit() {
        if (done) {
            throw new IllegalStateException("the recording is finished already");
        }
        done = true;
        List<Path> written = new ArrayList<>();
        int next = 0;
        try {
            if (preview != null) {
                try {
                    preview.close();
                } catch (UncheckedIOException e) {
                    throw cannotWrite(previewPath, e.getCause());
                }
                written.add(previewPath);
            }
            for (; next < recorders.size(); next++) {
                PoseRecorder r = recorders.get(next);
                try {
                    r.commit();
                } catch (IOException e) {
                    throw cannotWrite(r.target(), e);
                }
                if (r.target() != null) {
                    written.add(r.target());
                }
            }
            return written;
        } catch (RuntimeException e) {
            for (int i = next + 1; i < recorders.size(); i++) {
                abortQuietly(recorders.get(i));
            }
            if (next < recorders.size()) {
                abortQuietly(recorders.get(next));
            }
            throw e;
        }
    }

    /** Discards every output; the targets are left as they were. Idempotent. */
    void abort() {
        if (done) {
            return;
        }
        done = true;
        if (preview != null) {
            try {
                preview.abort();
            } catch (RuntimeException e) {
                LOG.warn("cannot discard the preview's temporary file: {}", e.toString());
            }
        }
        for (PoseRecorder r : recorders) {
            abortQuietly(r);
        }
    }

    private static void abortQuietly(PoseRecorder r) {
        try {
            r.abort();
        } catch (RuntimeException e) {
            LOG.warn("cannot discard the temporary file of {}: {}", r.target(), e.toString());
        }
    }

    private static InputException cannotWrite(Path target, IOException e) {
        return new InputException(target, "cannot write: " + reason(e), e);
    }

    /** Why a file could not be written, in words (the JDK's file exceptions carry only the path). */
    private static String reason(IOException e) {
        if (e instanceof FileSystemException f) {
            String why = f.getReason() != null ? f.getReason() : e.getClass().getSimpleName().replace("Exception", "");
            return why + (f.getFile() != null ? ": " + f.getFile() : "");
        }
        return e.getMessage() != null ? e.getMessage() : e.toString();
    }

    /** The pose CSV as a recorder. */
    static final class CsvRecorder implements PoseRecorder {
        private final Path target;
        private PoseCsvWriter writer;

        CsvRecorder(Path target) {
            this.target = target;
        }

        @Override
        public Path target() {
            return target;
        }

        @Override
        public void open(SessionInfo info) throws IOException {
            writer = new PoseCsvWriter(target, true);
        }

        @Override
        public void write(TrackedPose pose) {
            writer.write(pose);
        }

        @Override
        public void commit() throws IOException {
            writer.close();
        }

        @Override
        public void abort() {
            if (writer != null) {
                writer.abort();
            }
        }
    }
}
