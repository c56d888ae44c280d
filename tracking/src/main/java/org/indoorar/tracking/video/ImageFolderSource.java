package org.indoorar.tracking.video;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Stream;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.core.CvException;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * A folder of images (PNG, JPEG, BMP, TIFF, PGM/PPM) played as a video, in name order.
 *
 * <p>Name order is natural: runs of digits compare as numbers, so {@code img_2.png} comes before
 * {@code img_10.png}; otherwise names compare character by character, case-insensitively. Frame i
 * gets the timestamp {@code round(i * 1000 / fps)} ms. Every image must have the size of the first;
 * an image that cannot be decoded, or of another size, is a {@link VideoException} naming the file.
 */
public final class ImageFolderSource implements VideoSource {

    /** File extensions (lower case, without the dot) taken as images. */
    public static final Set<String> EXTENSIONS = Set.of("png", "jpg", "jpeg", "bmp", "tif", "tiff", "pgm", "ppm");

    private final Path folder;
    private final double fps;
    private List<Path> files;
    private int nextIndex;
    private int width;
    private int height;
    private volatile boolean closed;

    /**
     * @param folder the folder of images
     * @param fps    frames per second used for the timestamps (positive)
     */
    public ImageFolderSource(Path folder, double fps) {
        if (!(fps > 0) || !Double.isFinite(fps)) {
            throw new IllegalArgumentException("fps must be positive, got " + fps);
        }
        this.folder = folder;
        this.fps = fps;
    }

    /** The image files of a folder in the order they are played. */
    public static List<Path> listImages(Path folder) {
        if (!Files.isDirectory(folder)) {
            throw new VideoException(folder + ": not a folder of images");
        }
        try (Stream<Path> s = Files.list(folder)) {
            List<Path> out = new ArrayList<>(s.filter(Files::isRegularFile)
                    .filter(p -> EXTENSIONS.contains(extension(p)))
                    .toList());
            out.sort(Comparator.comparing(p -> p.getFileName().toString(), ImageFolderSource::compareNatural));
            return out;
        } catch (IOException e) {
            throw new VideoException(folder + ": cannot list the folder: " + e.getMessage(), e);
        }
    }

    private static String extension(Path p) {
        String n = p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot < 0 ? "" : n.substring(dot + 1).toLowerCase(Locale.ROOT);
    }

    /** Natural order: digit runs compare by value, the rest case-insensitively, ties by plain order. */
    static int compareNatural(String a, String b) {
        int i = 0;
        int j = 0;
        while (i < a.length() && j < b.length()) {
            char ca = a.charAt(i);
            char cb = b.charAt(j);
            if (Character.isDigit(ca) && Character.isDigit(cb)) {
                int si = i;
                int sj = j;
                while (i < a.length() && Character.isDigit(a.charAt(i))) {
                    i++;
                }
                while (j < b.length() && Character.isDigit(b.charAt(j))) {
                    j++;
                }
                String na = a.substring(si, i).replaceFirst("^0+(?=.)", "");
                String nb = b.substring(sj, j).replaceFirst("^0+(?=.)", "");
                int c = na.length() != nb.length() ? Integer.compare(na.length(), nb.length()) : na.compareTo(nb);
                if (c != 0) {
                    return c;
                }
            } else {
                int c = Character.compare(Character.toLowerCase(ca), Character.toLowerCase(cb));
                if (c != 0) {
                    return c;
                }
                i++;
                j++;
            }
        }
        int c = Integer.compare(a.length() - i, b.length() - j);
        return c != 0 ? c : a.compareTo(b);
    }

    @Override
    public void open() {
        OpenCvNatives.load();
        files = listImages(folder);
        if (files.isEmpty()) {
            throw new VideoException(folder + ": no images (" + String.join(", ", EXTENSIONS.stream().sorted().toList())
                    + ") in the folder");
        }
        Mat first = read(files.get(0));
        width = first.cols();
        height = first.rows();
        first.release();
        nextIndex = 0;
    }

    private static Mat read(Path file) {
        Mat m;
        try {
            m = Imgcodecs.imread(file.toString(), Imgcodecs.IMREAD_COLOR);
        } catch (CvException e) { // OpenCV refuses what the header declares (a size past its pixel limit)
            throw new VideoException(file, -1, "not a readable image: OpenCV refuses it ("
                    + e.getMessage().replaceAll("\\s+", " ").trim() + ")", e);
        }
        if (m.empty()) {
            m.release();
            throw new VideoException(file + ": not a readable image (corrupt, truncated or of an unknown format)");
        }
        return m;
    }

    @Override
    public Optional<Frame> next() {
        if (files == null) {
            throw new IllegalStateException("image folder " + folder + " is not open");
        }
        if (closed || nextIndex >= files.size()) {
            return Optional.empty();
        }
        Path file = files.get(nextIndex);
        Mat m = read(file);
        if (m.cols() != width || m.rows() != height) {
            int w = m.cols();
            int h = m.rows();
            m.release();
            throw new VideoException(file + ": image is " + w + "x" + h + " but the folder's first image is "
                    + width + "x" + height);
        }
        int index = nextIndex++;
        return Optional.of(new Frame(index, Math.round(index * 1000.0 / fps), m));
    }

    /** Number of images in the folder; valid after open. */
    @Override
    public int frameCount() {
        return files == null ? 0 : files.size();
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
        return "image folder " + folder;
    }

    @Override
    public void close() {
        closed = true;
    }
}
