package org.indoorar.app.cli.video;

import java.util.LinkedHashMap;
import java.util.Map;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.scene.video.MarkerPicture;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

/**
 * The printed patterns of a library's markers from OpenCV's own ArUco dictionary
 * ({@code generateImageMarker} at one pixel per cell, a one-cell black border), handed to the scene
 * module as plain grey levels.
 */
public final class MarkerPictures {

    private MarkerPictures() {
    }

    /** The picture of every marker of the library, by marker id. */
    public static Map<Integer, MarkerPicture> of(MarkerLibrary library) {
        OpenCvNatives.load();
        Dictionary dict = Objdetect.getPredefinedDictionary(library.dictionary().opencvId());
        int cells = library.dictionary().markerBits() + 2;
        Map<Integer, MarkerPicture> out = new LinkedHashMap<>();
        for (MarkerEntry m : library.markers()) {
            Mat img = new Mat();
            Objdetect.generateImageMarker(dict, m.markerId(), cells, img, 1);
            if (img.rows() != cells || img.cols() != cells || img.type() != CvType.CV_8UC1) {
                throw new IllegalStateException("OpenCV drew marker " + m.markerId() + " as " + img);
            }
            byte[] grey = new byte[cells * cells];
            img.get(0, 0, grey);
            img.release();
            out.put(m.markerId(), new MarkerPicture(m.markerId(), cells, grey));
        }
        return out;
    }
}
