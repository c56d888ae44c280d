package org.indoorar.config.library;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.indoorar.common.geom.Pose;
import org.joml.Matrix4dc;

/**
 * The marker library: an immutable list of markers with the CRS of their world coordinates and the
 * ArUco dictionary their ids belong to.
 *
 * <p>The tracking scale is a setting of the session, not of the file: it is not saved, and
 * {@link #withTrackingScale(double)} sets it for every marker at once (the thesis's
 * {@code testSetTrackingScale}).
 */
public record MarkerLibrary(String crs, ArucoDictionary dictionary, List<MarkerEntry> markers,
                            double trackingScale) {

    /** The default CRS: NAD83 / MTM zone 8 (Montreal). */
    public static final String DEFAULT_CRS = "EPSG:32188";

    public MarkerLibrary {
        crs = crs == null || crs.isBlank() ? DEFAULT_CRS : crs.trim();
        dictionary = dictionary == null ? ArucoDictionary.DEFAULT : dictionary;
        markers = List.copyOf(Objects.requireNonNull(markers, "markers"));
        if (!(trackingScale > 0) || !Double.isFinite(trackingScale)) {
            throw new IllegalArgumentException("tracking scale must be a positive number, got " + trackingScale);
        }
        Set<Integer> seen = new HashSet<>();
        for (MarkerEntry m : markers) {
            if (!seen.add(m.markerId())) {
                throw new IllegalArgumentException("MarkerId " + m.markerId() + " is used by more than one marker");
            }
            if (!dictionary.isValidId(m.markerId())) {
                throw new IllegalArgumentException("MarkerId " + m.markerId() + " is not in " + dictionary
                        + " (ids 0 to " + (dictionary.size() - 1) + ")");
            }
        }
    }

    public MarkerLibrary(String crs, ArucoDictionary dictionary, List<MarkerEntry> markers) {
        this(crs, dictionary, markers, 1.0);
    }

    public int size() {
        return markers.size();
    }

    /** The marker at a 0-based position; a clear error when out of range. */
    public MarkerEntry get(int index) {
        if (index < 0 || index >= markers.size()) {
            throw new IndexOutOfBoundsException("marker index " + index + " is out of range: the library has "
                    + markers.size() + " marker" + (markers.size() == 1 ? "" : "s"));
        }
        return markers.get(index);
    }

    public Optional<MarkerEntry> byId(int markerId) {
        return markers.stream().filter(m -> m.markerId() == markerId).findFirst();
    }

    /** This library with the marker added, or replacing the one with the same id (in place). */
    public MarkerLibrary withMarker(MarkerEntry marker) {
        List<MarkerEntry> out = new ArrayList<>(markers);
        int at = -1;
        for (int i = 0; i < out.size(); i++) {
            if (out.get(i).markerId() == marker.markerId()) {
                at = i;
            }
        }
        if (at >= 0) {
            out.set(at, marker);
        } else {
            out.add(marker);
        }
        return new MarkerLibrary(crs, dictionary, out, trackingScale);
    }

    /** This library with the given tracking scale for every marker. */
    public MarkerLibrary withTrackingScale(double scale) {
        return new MarkerLibrary(crs, dictionary, markers, scale);
    }

    /**
     * The user's pose in the world from one marker's pose in the camera, with this library's tracking scale.
     *
     * @see MarkerEntry#userInWorld(Matrix4dc, double)
     */
    public Pose userInWorld(int markerId, Matrix4dc cameraFromMarker) {
        MarkerEntry m = byId(markerId).orElseThrow(
                () -> new IllegalArgumentException("no marker with id " + markerId + " in the library"));
        return m.userInWorld(cameraFromMarker, trackingScale);
    }
}
