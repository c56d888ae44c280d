package org.indoorar.gis.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.Layers;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class TrackLayersTest {

    @TempDir
    Path dir;

    /** A walk east along a corridor near the Hall Building, turning, with two lost frames. */
    static List<TrackedPose> walk() {
        List<TrackedPose> t = new ArrayList<>();
        for (int i = 0; i < 40; i++) {
            if (i == 12 || i == 13) {
                t.add(TrackedPose.untracked(i, i * 33L));
                continue;
            }
            double yaw = Math.toRadians(i * 4.0); // heading grows by 4 degrees a frame
            // Camera looking horizontally along heading yaw: camera z -> (sin yaw, cos yaw, 0),
            // camera x -> (cos yaw, -sin yaw, 0), camera y -> (0, 0, -1).
            double[][] r = {
                    {Math.cos(yaw), 0, Math.sin(yaw)},
                    {-Math.sin(yaw), 0, Math.cos(yaw)},
                    {0, -1, 0}};
            double[] q = quat(r);
            Vec3 centre = new Vec3(298_520.125 + i * 0.5, 5_039_480.5 + i * 0.25, 31.4 + i * 0.01);
            t.add(new TrackedPose(i, i * 33L, true, new Pose(centre, new Quat(q[0], q[1], q[2], q[3])),
                    i % 2 == 0 ? List.of(3, 7) : List.of(11)));
        }
        return t;
    }

    static double[] quat(double[][] m) {
        double tr = m[0][0] + m[1][1] + m[2][2];
        double w;
        double x;
        double y;
        double z;
        if (tr > 0) {
            double s = Math.sqrt(tr + 1) * 2;
            w = s / 4;
            x = (m[2][1] - m[1][2]) / s;
            y = (m[0][2] - m[2][0]) / s;
            z = (m[1][0] - m[0][1]) / s;
        } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
            double s = Math.sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
            w = (m[2][1] - m[1][2]) / s;
            x = s / 4;
            y = (m[0][1] + m[1][0]) / s;
            z = (m[0][2] + m[2][0]) / s;
        } else if (m[1][1] > m[2][2]) {
            double s = Math.sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
            w = (m[0][2] - m[2][0]) / s;
            x = (m[0][1] + m[1][0]) / s;
            y = s / 4;
            z = (m[1][2] + m[2][1]) / s;
        } else {
            double s = Math.sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
            w = (m[1][0] - m[0][1]) / s;
            x = (m[0][2] + m[2][0]) / s;
            y = (m[1][2] + m[2][1]) / s;
            z = s / 4;
        }
        return new double[] {w, x, y, z};
    }

    @Test
    void headingIsTheOpticalAxisClockwiseFromNorth() {
        List<TrackedPose> w = walk();
        assertThat(w.get(0).headingDeg()).isCloseTo(0.0, within(1e-9));
        assertThat(w.get(10).headingDeg()).isCloseTo(40.0, within(1e-9));
        assertThat(w.get(12).headingDeg()).isNaN();
    }

    @ParameterizedTest
    @ValueSource(strings = {"track.gpkg", "track.geojson"})
    void roundTrips(String name) throws Exception {
        Path f = dir.resolve(name);
        List<TrackedPose> w = walk();
        TrackLayers.write(w, Crs.MTM8, f);
        List<TrackedPose> back = TrackLayers.read(f, Crs.MTM8);
        assertThat(back).hasSameSizeAs(w);
        for (int i = 0; i < w.size(); i++) {
            TrackedPose a = w.get(i);
            TrackedPose b = back.get(i);
            assertThat(b.frame()).isEqualTo(a.frame());
            assertThat(b.timeMs()).isEqualTo(a.timeMs());
            assertThat(b.tracked()).isEqualTo(a.tracked());
            if (a.tracked()) {
                // GeoJSON goes through WGS 84 and back: a tenth of a millimetre at most.
                assertThat(b.pose().position().x()).isCloseTo(a.pose().position().x(), within(1e-4));
                assertThat(b.pose().position().y()).isCloseTo(a.pose().position().y(), within(1e-4));
                assertThat(b.pose().position().z()).isEqualTo(a.pose().position().z());
                assertThat(b.pose().rotation().w()).isEqualTo(a.pose().rotation().w());
                assertThat(b.pose().rotation().z()).isEqualTo(a.pose().rotation().z());
                assertThat(b.markers()).isEqualTo(a.markers());
                assertThat(b.headingDeg()).isCloseTo(a.headingDeg(), within(1e-9));
            }
        }
        // The layer is an ordinary GIS point layer with the attributes others can read.
        FeatureLayer layer = Layers.read(f).get(0);
        assertThat(layer.attributeNames()).contains("frame", "time_ms", "tracked", "heading_deg", "markers");
        assertThat(layer.crs()).isEqualTo(name.endsWith(".gpkg") ? Crs.MTM8 : Crs.WGS84);
        assertThat(TrackLayers.trail(back)).hasSize(2);
        assertThat(dir.toFile().list()).containsExactly(name); // no temporary file left behind
    }

    @Test
    void poseCsvIsReadAndBadRowsNamed() throws Exception {
        Path csv = dir.resolve("poses.csv");
        Files.writeString(csv, PoseCsv.HEADER + "\n"
                + "0,0,1,298520.1,5039480.5,31.4,1,0,0,0,3;7\n"
                + "1,33,0,,,,,,,,\n"
                + "2,66,1,298521.1,5039481.5,31.4,0.7071067811865476,0,0,0.7071067811865476,11\n");
        List<TrackedPose> t = TrackLayers.read(csv, Crs.MTM8);
        assertThat(t).hasSize(3);
        assertThat(t.get(0).markers()).containsExactly(3, 7);
        assertThat(t.get(1).tracked()).isFalse();
        assertThat(t.get(2).pose().position().x()).isEqualTo(298521.1);

        // the one pose CSV codec checks the rows, with file, line and column
        Files.writeString(csv, PoseCsv.HEADER + "\n0,0,1,298520.1,north,31.4,1,0,0,0,3\n");
        assertThatThrownBy(() -> TrackLayers.read(csv, Crs.MTM8)).isInstanceOf(InputException.class)
                .hasMessage(csv + ":2:16: y is not a number: \"north\"");
        Files.writeString(csv, "frame,time,x\n");
        assertThatThrownBy(() -> TrackLayers.read(csv, Crs.MTM8)).hasMessageStartingWith(csv + ":1:1: the header must be");
    }

    @Test
    void aFailedWriteKeepsTheOldFile() throws Exception {
        Path f = dir.resolve("track.gpkg");
        TrackLayers.write(walk(), Crs.MTM8, f);
        byte[] before = Files.readAllBytes(f);
        assertThatThrownBy(() -> TrackLayers.write(walk(), new Crs("EPSG:999999"), f)).isInstanceOf(Exception.class);
        assertThat(Files.readAllBytes(f)).isEqualTo(before);
        assertThat(dir.toFile().list()).containsExactly("track.gpkg");
    }
}
