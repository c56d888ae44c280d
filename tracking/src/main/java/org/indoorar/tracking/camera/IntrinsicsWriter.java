package org.indoorar.tracking.camera;

import java.io.StringWriter;
import java.util.Map;

/**
 * Writes camera intrinsics as OpenCV's calibration does, in FileStorage YAML or XML: extra scalar keys
 * first, then {@code image_width}, {@code image_height}, {@code camera_matrix} and
 * {@code distortion_coefficients}. Numbers are written so that reading them back gives the same
 * doubles.
 */
final class IntrinsicsWriter {

    private IntrinsicsWriter() {
    }

    private static String num(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return (long) v + ".";
        }
        return Double.toString(v).replace("E", "e");
    }

    private static String scalar(Object v) {
        if (v instanceof Integer || v instanceof Long) {
            return v.toString();
        }
        if (v instanceof Number n) {
            return Double.toString(n.doubleValue()).replace("E", "e");
        }
        return "\"" + String.valueOf(v).replace("\"", "'") + "\"";
    }

    static String toYaml(CameraIntrinsics k, Map<String, ?> extras) {
        StringBuilder sb = new StringBuilder("%YAML:1.0\n---\n");
        extras.forEach((key, v) -> sb.append(key).append(": ").append(scalar(v)).append('\n'));
        sb.append("image_width: ").append(k.width()).append('\n');
        sb.append("image_height: ").append(k.height()).append('\n');
        yamlMatrix(sb, "camera_matrix", 3, 3, new double[] {k.fx(), 0, k.cx(), 0, k.fy(), k.cy(), 0, 0, 1});
        double[] d = k.distortion();
        yamlMatrix(sb, "distortion_coefficients", 1, d.length, d);
        return sb.toString();
    }

    private static void yamlMatrix(StringBuilder sb, String key, int rows, int cols, double[] data) {
        sb.append(key).append(": !!opencv-matrix\n");
        sb.append("   rows: ").append(rows).append('\n');
        sb.append("   cols: ").append(cols).append('\n');
        sb.append("   dt: d\n");
        sb.append("   data: [");
        for (int j = 0; j < data.length; j++) {
            sb.append(j == 0 ? " " : ", ");
            if (j > 0 && j % 4 == 0) {
                sb.append("\n       ");
            }
            sb.append(num(data[j]));
        }
        sb.append(" ]\n");
    }

    static String toXml(CameraIntrinsics k, Map<String, ?> extras) {
        StringWriter w = new StringWriter();
        w.write("<?xml version=\"1.0\"?>\n<opencv_storage>\n");
        extras.forEach((key, v) -> w.write("<" + key + ">" + escape(scalar(v)) + "</" + key + ">\n"));
        w.write("<image_width>" + k.width() + "</image_width>\n");
        w.write("<image_height>" + k.height() + "</image_height>\n");
        xmlMatrix(w, "camera_matrix", 3, 3, new double[] {k.fx(), 0, k.cx(), 0, k.fy(), k.cy(), 0, 0, 1});
        double[] d = k.distortion();
        xmlMatrix(w, "distortion_coefficients", 1, d.length, d);
        w.write("</opencv_storage>\n");
        return w.toString();
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    private static void xmlMatrix(StringWriter w, String key, int rows, int cols, double[] data) {
        w.write("<" + key + " type_id=\"opencv-matrix\">\n");
        w.write("  <rows>" + rows + "</rows>\n  <cols>" + cols + "</cols>\n  <dt>d</dt>\n  <data>\n   ");
        for (int j = 0; j < data.length; j++) {
            w.write(" " + num(data[j]));
            if (j % 4 == 3 && j + 1 < data.length) {
                w.write("\n   ");
            }
        }
        w.write("</data></" + key + ">\n");
    }
}
