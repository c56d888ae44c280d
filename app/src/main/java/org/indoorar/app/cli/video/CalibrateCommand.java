package org.indoorar.app.cli.video;

import static org.indoorar.common.io.OutputPaths.named;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.CharucoBoardSpec;
import org.indoorar.tracking.camera.CharucoCalibrator;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.video.CameraSource;
import org.indoorar.tracking.video.ImageFolderSource;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar calibrate}: camera intrinsics from views of a ChArUco board. */
@Command(name = "calibrate", mixinStandardHelpOptions = true,
        description = {"Calibrate a camera from views of a ChArUco board (photos or a live camera).",
                "",
                "Writes the camera's intrinsics as an OpenCV FileStorage file (.yml or .xml), and prints the board "
                        + "corners found in each view and the RMS reprojection error.",
                "",
                "Example:",
                "  indoorar calibrate --charuco 5x7:0.04:0.02:DICT_6X6_250 \\",
                "      --images calib/ --out camera.yml"})
public final class CalibrateCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--charuco", required = true, paramLabel = "COLSxROWS:SQUARE_M:MARKER_M:DICTIONARY",
            description = "The board: squares across and down, the side of a square and of a marker in metres, "
                    + "and the ArUco dictionary. For a board made by OpenCV before 4.6, add \":legacy\" at the end.")
    String charuco;

    static final class Input {
        @Option(names = "--images", paramLabel = "DIR", description = "A folder of photos of the board")
        Path images;

        @Option(names = "--camera-index", paramLabel = "I", description = "A live camera (V4L2 index)")
        Integer cameraIndex;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Input input;

    @Option(names = "--size", paramLabel = "WxH", description = "Live camera: resolution to ask for (e.g. 1280x720)")
    String size;

    @Option(names = "--fps", paramLabel = "F", description = "Live camera: frame rate to ask for")
    double fps;

    @Option(names = "--views", defaultValue = "20", paramLabel = "N",
            description = "Live camera: views of the board to collect (default ${DEFAULT-VALUE})")
    int views;

    @Option(names = "--interval-ms", defaultValue = "700", paramLabel = "MS",
            description = "Live camera: least time between two collected views (default ${DEFAULT-VALUE}); move the"
                    + " board between views")
    long intervalMs;

    @Option(names = "--out", required = true, paramLabel = "FILE", description = "Intrinsics file to write (.yml or .xml)")
    Path out;

    @Override
    public Integer call() throws IOException {
        CharucoBoardSpec board;
        try {
            board = CharucoBoardSpec.parse(charuco);
        } catch (IllegalArgumentException e) {
            throw new UserError("--charuco: " + e.getMessage());
        }
        PrintWriter o = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        List<Path> images = input.images == null ? List.of() : images(input.images);
        OutputPaths.refuseOverwritingInputs(images.stream().map(f -> named("image", f)).toList(), List.of(named("--out", out)));
        CharucoCalibrator.Result r;
        try (CharucoCalibrator cal = new CharucoCalibrator(board)) {
            if (input.images != null) {
                fromFolder(cal, images, o);
            } else {
                fromCamera(cal, err);
            }
            try {
                r = cal.calibrate();
            } catch (IllegalStateException e) {
                throw new UserError(e.getMessage());
            }
        }
        CameraIntrinsics k = r.intrinsics();
        Map<String, Object> extras = new LinkedHashMap<>();
        extras.put("calibration_time", Instant.now().toString());
        extras.put("board", board.toString());
        extras.put("views_used", r.perViewRmsPx().size());
        extras.put("avg_reprojection_error", r.rmsPx());
        try {
            IntrinsicsFiles.write(out, k, extras);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        o.printf(Locale.ROOT, "views used: %d of %d%n", r.perViewRmsPx().size(), r.views().size());
        o.printf(Locale.ROOT, "image size: %dx%d%n", k.width(), k.height());
        o.printf(Locale.ROOT, "fx %.3f  fy %.3f  cx %.3f  cy %.3f  (horizontal field of view %.1f deg)%n",
                k.fx(), k.fy(), k.cx(), k.cy(), k.horizontalFovDeg());
        double[] d = k.distortion();
        StringBuilder ds = new StringBuilder();
        for (double v : d) {
            ds.append(String.format(Locale.ROOT, " %.6g", v));
        }
        o.println("distortion (k1 k2 p1 p2 k3):" + ds);
        o.printf(Locale.ROOT, "RMS reprojection error: %.4f px%n", r.rmsPx());
        o.println("wrote " + out);
        o.flush();
        return ExitCodes.OK;
    }

    /** The board's photos in the folder. */
    private static List<Path> images(Path dir) {
        List<Path> files = ImageFolderSource.listImages(dir);
        if (files.isEmpty()) {
            throw new UserError(dir + ": no images (png, jpg, bmp, tif) in the folder");
        }
        return files;
    }

    private static void fromFolder(CharucoCalibrator cal, List<Path> files, PrintWriter o) {
        for (Path f : files) {
            Mat img = Imgcodecs.imread(f.toString());
            if (img.empty()) {
                throw new UserError(f + ": not a readable image");
            }
            CharucoCalibrator.View v;
            try {
                v = cal.addView(img, f.getFileName().toString());
            } catch (IllegalArgumentException e) {
                throw new UserError(e.getMessage());
            } finally {
                img.release();
            }
            o.printf(Locale.ROOT, "%-28s %3d corners%s%n", v.name(), v.corners(), v.used() ? "" : "  (not used)");
        }
    }

    private void fromCamera(CharucoCalibrator cal, PrintWriter err) {
        if (views < CharucoCalibrator.MIN_VIEWS) {
            throw new UserError("--views must be at least " + CharucoCalibrator.MIN_VIEWS);
        }
        CameraSource.Settings s = CameraSource.Settings.of(input.cameraIndex);
        if (size != null) {
            int[] wh = Sizes.parse("--size", size, "1280x720");
            s = s.withResolution(wh[0], wh[1]);
        }
        if (fps > 0) {
            s = s.withFps(fps);
        }
        try (CameraSource cam = new CameraSource(s, e -> err.println(e.message()))) {
            cam.open();
            err.printf(Locale.ROOT, "camera %d: %dx%d at %.1f fps; show the board from many angles and distances%n",
                    input.cameraIndex, cam.width(), cam.height(), cam.fps());
            cal.collect(cam, views, intervalMs, err::println);
        } catch (IllegalArgumentException e) {
            throw new UserError(e.getMessage(), e);
        }
        if (Files.exists(out) && !Files.isRegularFile(out)) {
            throw new UserError(out + ": is not a file");
        }
    }
}
