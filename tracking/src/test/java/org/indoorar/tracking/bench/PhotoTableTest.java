package org.indoorar.tracking.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.testing.RealData;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.junit.jupiter.api.Test;

/** The photo source: its conversions on known values, and the real photos of OpenCV's tutorial. */
class PhotoTableTest {

    @Test
    void aRodriguesVectorTurnsAboutItsAxisByItsLength() {
        Quat q = PhotoTable.rodrigues(0, 0, Math.PI / 2);
        Vec3 x = q.rotate(new Vec3(1, 0, 0));
        assertThat(x.x()).isCloseTo(0, within(1e-12));
        assertThat(x.y()).isCloseTo(1, within(1e-12));
        assertThat(PhotoTable.rodrigues(0, 0, 0)).isEqualTo(Quat.IDENTITY);
        Quat r = PhotoTable.rodrigues(0.3, -0.2, 0.1);
        assertThat(Math.toDegrees(r.angleTo(Quat.IDENTITY))).isCloseTo(Math.toDegrees(Math.sqrt(0.14)), within(1e-9));
    }

    @Test
    void theInverseOfAPoseUndoesIt() {
        Pose p = new Pose(new Vec3(0.1, -0.2, 0.4), PhotoTable.rodrigues(-0.4, 0.1, 0.3));
        Pose inv = PhotoTable.inverse(p);
        Vec3 point = new Vec3(0.03, 0.05, 0);
        Vec3 back = inv.transformPoint(p.transformPoint(point));
        assertThat(back.distance(point)).isLessThan(1e-12);
        // the camera centre in the board: the board's origin seen from it is at tvec
        assertThat(p.transformPoint(inv.position()).length()).isLessThan(1e-12);
    }

    @Test
    void theBoardLibraryHasTheTutorialsSeventeenMarkersOnTheWhiteSquares() {
        MarkerLibrary b = PhotoTable.charucoBoard();
        assertThat(b.size()).isEqualTo(17);
        // row 0: squares 1 and 3 (the top-left square is black); row 1: squares 0, 2 and 4
        assertThat(b.get(0).location()).isEqualTo(new Vec3(0.06, 0.02, 0));
        assertThat(b.get(1).location()).isEqualTo(new Vec3(0.14, 0.02, 0));
        assertThat(b.get(2).location()).isEqualTo(new Vec3(0.02, 0.06, 0));
        assertThat(b.get(16).location()).isEqualTo(new Vec3(0.14, 0.26, 0));
        // OpenCV's corner order in the board frame (y down): top-left has the smallest x and y
        MarkerEntry m = b.get(0);
        List<Vec3> c = m.cornersInWorld();
        assertThat(c.get(0).x()).isCloseTo(0.05, within(1e-12));
        assertThat(c.get(0).y()).isCloseTo(0.01, within(1e-12));
        assertThat(c.get(2).x()).isCloseTo(0.07, within(1e-12));
        assertThat(c.get(2).y()).isCloseTo(0.03, within(1e-12));
    }

    @Test
    void onTheTutorialPhotosTheTrackerAgreesWithTheChArUcoReference() {
        Path dir = RealData.path(RealData.ARUCO_TUTORIAL);
        ByteArrayOutputStream progress = new ByteArrayOutputStream();
        List<PhotoTable.Row> rows = new PhotoTable(new PrintStream(progress, true, StandardCharsets.UTF_8))
                .measure(dir);
        List<PhotoTable.Row> board = rows.stream().filter(r -> r.marker() < 0).toList();
        assertThat(board).extracting(PhotoTable.Row::photo).contains("choriginal.jpg", "img_00.jpg", "img_03.jpg",
                "chocclusion_original.jpg");
        for (PhotoTable.Row r : board) {
            if (r.method().equals("indoorar")) {
                // the camera 0.4 m from the board: within 3 mm and 0.5 degrees of the pose from the
                // 24 ChArUco corners, an estimate the tracker did not make
                assertThat(r.positionMm()).as(r.photo()).isLessThan(3);
                assertThat(r.angleDeg()).as(r.photo()).isLessThan(0.5);
                assertThat(r.found()).as(r.photo()).isGreaterThanOrEqualTo(r.photo().contains("occlusion") ? 12 : 17);
            }
        }
        // plain OpenCV's per-marker poses on the single-marker photo reproduce the reference, which was made
        // that way (OpenCV 4.10's IPPE_SQUARE on its own corners): the conventions of the harness agree
        List<PhotoTable.Row> single = rows.stream().filter(r -> r.marker() >= 0).toList();
        assertThat(single).hasSize(12);
        assertThat(single).filteredOn(r -> r.method().equals("opencv")).allSatisfy(r -> {
            assertThat(r.positionMm()).isLessThan(0.5);
            assertThat(r.angleDeg()).isLessThan(0.1);
            assertThat(r.cornerPx()).isLessThanOrEqualTo(1.0); // OpenCV's test allows 1 px
        });
        assertThat(single).filteredOn(r -> r.method().equals("indoorar")).allSatisfy(r ->
                assertThat(r.cornerPx()).isLessThan(1.25));
    }
}
