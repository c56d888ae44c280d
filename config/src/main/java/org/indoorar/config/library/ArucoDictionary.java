package org.indoorar.config.library;

import java.util.Arrays;
import java.util.Optional;

/**
 * OpenCV's predefined ArUco dictionaries, by the names OpenCV gives them (cv::aruco::PREDEFINED_DICTIONARY_NAME),
 * with OpenCV's integer id and the number of markers each holds.
 *
 * <p>The library file names a dictionary by its name; the tracker passes {@link #opencvId()} to
 * {@code Objdetect.getPredefinedDictionary}. A marker id is valid for a dictionary when it is in
 * [0, {@link #size()}).
 */
public enum ArucoDictionary {
    DICT_4X4_50(0, 50, 4), DICT_4X4_100(1, 100, 4), DICT_4X4_250(2, 250, 4), DICT_4X4_1000(3, 1000, 4),
    DICT_5X5_50(4, 50, 5), DICT_5X5_100(5, 100, 5), DICT_5X5_250(6, 250, 5), DICT_5X5_1000(7, 1000, 5),
    DICT_6X6_50(8, 50, 6), DICT_6X6_100(9, 100, 6), DICT_6X6_250(10, 250, 6), DICT_6X6_1000(11, 1000, 6),
    DICT_7X7_50(12, 50, 7), DICT_7X7_100(13, 100, 7), DICT_7X7_250(14, 250, 7), DICT_7X7_1000(15, 1000, 7),
    DICT_ARUCO_ORIGINAL(16, 1024, 5),
    DICT_APRILTAG_16h5(17, 30, 4), DICT_APRILTAG_25h9(18, 35, 5), DICT_APRILTAG_36h10(19, 2320, 6),
    DICT_APRILTAG_36h11(20, 587, 6), DICT_ARUCO_MIP_36h12(21, 250, 6);

    /** The default of the library format. */
    public static final ArucoDictionary DEFAULT = DICT_4X4_50;

    private final int opencvId;
    private final int size;
    private final int bits;

    ArucoDictionary(int opencvId, int size, int bits) {
        this.opencvId = opencvId;
        this.size = size;
        this.bits = bits;
    }

    /** OpenCV's integer constant for this dictionary (e.g. {@code Objdetect.DICT_4X4_50}). */
    public int opencvId() {
        return opencvId;
    }

    /** How many markers the dictionary holds; valid ids are 0 to size-1. */
    public int size() {
        return size;
    }

    /** Bits along one side of the marker's inner grid (4 for 4x4), without the black border. */
    public int markerBits() {
        return bits;
    }

    public boolean isValidId(int id) {
        return id >= 0 && id < size;
    }

    /** Looks a dictionary up by its OpenCV name, ignoring case. */
    public static Optional<ArucoDictionary> byName(String name) {
        if (name == null) {
            return Optional.empty();
        }
        String n = name.trim();
        return Arrays.stream(values()).filter(d -> d.name().equalsIgnoreCase(n)).findFirst();
    }
}
