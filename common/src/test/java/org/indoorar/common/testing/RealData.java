package org.indoorar.common.testing;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

/**
 * The real data beside the project (photos of markers, VRML97 test scenes, building footprints):
 * {@code realdata/} under the folder named by the system property {@code indoorar.sharedDir},
 * which the build sets. It is not part of the project, so a test that needs it is skipped
 * (not failed) when it is absent. The one lookup every module's tests use (common's test jar).
 */
public final class RealData {

    /** The system property naming the shared folder. */
    public static final String PROPERTY = "indoorar.sharedDir";

    /** The Concordia footprints (OpenStreetMap, ODbL) in EPSG:32188. */
    public static final String CONCORDIA = "gis_concordia_osm_footprints";
    /** The xj3d VRML97 parser test scenes. */
    public static final String XJ3D = "vrml97_xj3d_parsetest";
    /** OpenCV contrib's ArUco tutorial photos (DICT_6X6_250), with intrinsics and expected corners. */
    public static final String ARUCO_TUTORIAL = "aruco_opencv_contrib_tutorial";

    private RealData() {
    }

    /**
     * The file or folder at {@code relative} under realdata (for example
     * {@code "gis_concordia_osm_footprints/sgw.geojson"}); the calling test is skipped when the
     * shared folder is not set or the path is not there.
     */
    public static Path path(String relative) {
        String dir = System.getProperty(PROPERTY);
        assumeTrue(dir != null && !dir.isBlank(), PROPERTY + " is not set: the real data is not available");
        Path p = Path.of(dir, "realdata").resolve(relative);
        assumeTrue(Files.exists(p), "real data absent: " + relative);
        return p;
    }

    /**
     * A file or folder at {@code relative} under the shared folder itself (the thesis's text and
     * its printed examples are in {@code thesis/}); skipped like {@link #path}.
     */
    public static Path shared(String relative) {
        String dir = System.getProperty(PROPERTY);
        assumeTrue(dir != null && !dir.isBlank(), PROPERTY + " is not set: the shared data is not available");
        Path p = Path.of(dir).resolve(relative);
        assumeTrue(Files.exists(p), "shared data absent: " + relative);
        return p;
    }

    /** A file of the Concordia footprints folder. */
    public static Path concordia(String name) {
        return path(CONCORDIA + "/" + name);
    }
}
