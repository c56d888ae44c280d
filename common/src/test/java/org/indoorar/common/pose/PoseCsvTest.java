package org.indoorar.common.pose;

import org.indoorar.common.error.InputException;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PoseCsvTest {

    @TempDir
    Path dir;

    private static TrackedPose tracked(int frame, long t, double e, double n, double h, List<Integer> ids) {
        Quaterniond q = new Quaterniond().rotationXYZ(0.3 + frame, -1.1, 2.0);
        return new TrackedPose(frame, t, true, new Pose(new Vec3(e, n, h), Quat.of(q)), ids);
    }

    @Test
    void roundTripKeepsWorldCoordinatesToTheMicrometre() throws Exception {
        List<TrackedPose> track = List.of(
                tracked(0, 0, 299_876.123456, 5_039_511.305127, 31.5, List.of(3)),
                TrackedPose.untracked(1, 33),
                tracked(2, 67, 299_876.2, 5_039_511.4, 31.55, List.of(3, 7, 12)));
        Path f = dir.resolve("poses.csv");
        PoseCsv.write(f, track);
        List<String> lines = Files.readAllLines(f);
        assertThat(lines.get(0)).isEqualTo("frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers");
        assertThat(lines.get(2)).isEqualTo("1,33,0,,,,,,,,");
        assertThat(lines.get(3)).endsWith(",3;7;12");
        List<TrackedPose> back = PoseCsv.read(f);
        assertThat(back).hasSize(3);
        for (int i = 0; i < 3; i++) {
            TrackedPose a = track.get(i);
            TrackedPose b = back.get(i);
            assertThat(b.frame()).isEqualTo(a.frame());
            assertThat(b.timeMs()).isEqualTo(a.timeMs());
            assertThat(b.tracked()).isEqualTo(a.tracked());
            assertThat(b.markers()).isEqualTo(a.markers());
            if (a.tracked()) {
                assertThat(b.pose().position().x()).isCloseTo(a.pose().position().x(), within(5e-7));
                assertThat(b.pose().position().y()).isCloseTo(a.pose().position().y(), within(5e-7));
                assertThat(b.pose().position().z()).isCloseTo(a.pose().position().z(), within(5e-7));
                assertThat(b.pose().rotation().angleTo(a.pose().rotation())).isLessThan(1e-8);
            }
        }
        assertThat(back.get(0).pose().position().y()).isEqualTo(5_039_511.305127);
    }

    @Test
    void readsWindowsLineEndsAndAByteOrderMark() throws Exception {
        Path f = dir.resolve("crlf.csv");
        Files.writeString(f, "\uFEFF" + PoseCsv.HEADER + "\r\n0,0,1,300000.5,5039511.25,30,1,0,0,0,4\r\n1,33,0,,,,,,,,\r\n");
        List<TrackedPose> t = PoseCsv.read(f);
        assertThat(t).hasSize(2);
        assertThat(t.get(0).markers()).containsExactly(4);
        assertThat(t.get(1).tracked()).isFalse();
    }

    @Test
    void aFailedWriteLeavesTheGoodFile() throws Exception {
        Path f = dir.resolve("poses.csv");
        PoseCsv.write(f, List.of(TrackedPose.untracked(0, 0)));
        String good = Files.readString(f);
        PoseCsvWriter w = new PoseCsvWriter(f);
        w.write(TrackedPose.untracked(0, 0));
        w.write(TrackedPose.untracked(1, 10));
        w.flush();
        assertThat(Files.readString(f)).isEqualTo(good);
        w.abort();
        assertThat(Files.readString(f)).isEqualTo(good);
        try (var s = Files.list(dir)) {
            assertThat(s.toList()).containsExactly(f);
        }
    }

    private Path csv(String... rows) throws Exception {
        Path f = dir.resolve("bad.csv");
        Files.writeString(f, PoseCsv.HEADER + "\n" + String.join("\n", rows) + "\n");
        return f;
    }

    @Test
    void badRowsNameLineAndColumn() throws Exception {
        String ok = "0,0,1,300000.5,5039511.25,30,1,0,0,0,4";
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "1,33,1,300000.5,5039511.25,3O,1,0,0,0,4")))
                .isInstanceOf(InputException.class)
                .hasMessageEndingWith("bad.csv:3:28: z is not a number: \"3O\"");
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "1,33,1,1,2,3,0.9,0,0,0,4")))
                .isInstanceOf(InputException.class).hasMessageContaining("bad.csv:3:").hasMessageContaining("norm 1");
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "1,33,0,1,,,,,,,")))
                .isInstanceOf(InputException.class).hasMessageContaining("bad.csv:3:8: an untracked row");
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "1,33,1,1,2,3,1,0,0,0")))
                .isInstanceOf(InputException.class).hasMessageContaining("bad.csv:3:1: expected 11 fields");
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "0,40,0,,,,,,,,")))
                .isInstanceOf(InputException.class).hasMessageContaining("bad.csv:3:1: frame 0 does not come after");
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "1,33,2,,,,,,,,")))
                .isInstanceOf(InputException.class).hasMessageContaining("tracked must be 0 or 1");
        assertThatThrownBy(() -> PoseCsv.read(csv(ok, "1,33,1,1,2,3,1,0,0,0,4;x")))
                .isInstanceOf(InputException.class).hasMessageContaining("bad.csv:3:").hasMessageContaining("marker id");
        Path h = dir.resolve("h.csv");
        Files.writeString(h, "frame,time,tracked\n");
        assertThatThrownBy(() -> PoseCsv.read(h)).isInstanceOf(InputException.class)
                .hasMessageContaining("h.csv:1:1: the header must be");
    }

    /** The contract: readers ignore unknown trailing columns (track appends err_mm). gis's reader refused them. */
    @Test
    void trailingColumnsAreIgnored() throws Exception {
        Path f = dir.resolve("err.csv");
        Files.writeString(f, PoseCsv.HEADER + ",err_mm,note\n"
                + "0,0,1,300000.5,5039511.25,30,1,0,0,0,4;7,3.2,first\n"
                + "1,33,0,,,,,,,,,\n");
        List<TrackedPose> t = PoseCsv.read(f);
        assertThat(t).hasSize(2);
        assertThat(t.get(0).pose().position().x()).isEqualTo(300000.5);
        assertThat(t.get(0).markers()).containsExactly(4, 7);
        assertThat(t.get(1).tracked()).isFalse();
        // a header that only starts like the contract's is still refused
        Files.writeString(f, PoseCsv.HEADER + "x\n");
        assertThatThrownBy(() -> PoseCsv.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("err.csv:1:1: the header must be");
    }

    /**
     * The tracker's err_mm column: read from a file written by hand (3.2, empty, absent), written back
     * through the writer with the column and read again; a file without it reads NaN; a bad value is an
     * error at its column.
     */
    @Test
    void theErrorColumnIsReadWrittenAndCheckedAndOldFilesStayReadable() throws Exception {
        Path f = dir.resolve("e.csv");
        Files.writeString(f, PoseCsv.HEADER_WITH_ERROR + "\n"
                + "0,0,1,300000.5,5039511.25,30,1,0,0,0,4;7,3.2\n"
                + "1,33,1,300000.5,5039511.25,30,1,0,0,0,4,\n"
                + "2,66,0,,,,,,,,,\n");
        List<TrackedPose> t = PoseCsv.read(f);
        assertThat(t.get(0).errMm()).isEqualTo(3.2);
        assertThat(t.get(1).errMm()).isNaN();
        assertThat(t.get(2).errMm()).isNaN();
        Path back = dir.resolve("back.csv");
        try (PoseCsvWriter w = new PoseCsvWriter(back, true)) {
            t.forEach(w::write);
        }
        assertThat(Files.readAllLines(back)).containsExactly(PoseCsv.HEADER_WITH_ERROR,
                "0,0,1,300000.500000,5039511.250000,30.000000,1.000000000,0.000000000,0.000000000,0.000000000,4;7,3.20",
                "1,33,1,300000.500000,5039511.250000,30.000000,1.000000000,0.000000000,0.000000000,0.000000000,4,",
                "2,66,0,,,,,,,,,");
        assertThat(PoseCsv.read(back)).isEqualTo(t);
        Path old = dir.resolve("old.csv");
        Files.writeString(old, PoseCsv.HEADER + "\n0,0,1,300000.5,5039511.25,30,1,0,0,0,4\n");
        assertThat(PoseCsv.read(old).get(0).errMm()).isNaN();
        Files.writeString(f, PoseCsv.HEADER_WITH_ERROR + "\n0,0,1,300000.5,5039511.25,30,1,0,0,0,4,-1\n");
        assertThatThrownBy(() -> PoseCsv.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("e.csv:2:40: err_mm must be empty or a number of 0 or more");
    }

    /** An endless input (a pipe, /dev/zero) ended in an OutOfMemoryError; it stops at the stated limit. */
    @Test
    void aPoseCsvHasASizeLimit() throws Exception {
        Path f = dir.resolve("big.csv");
        StringBuilder sb = new StringBuilder(PoseCsv.HEADER).append('\n');
        for (int i = 0; i < 100; i++) {
            sb.append(i).append(',').append(i * 33).append(",0,,,,,,,,\n");
        }
        Files.writeString(f, sb);
        assertThat(PoseCsv.read(f, 1 << 20)).hasSize(100);
        assertThatThrownBy(() -> PoseCsv.read(f, 1000)).isInstanceOf(InputException.class)
                .hasMessageContaining("big.csv: is ").hasMessageContaining("a pose CSV may be at most");
        Path zero = Path.of("/dev/zero");
        if (Files.isReadable(zero)) {
            assertThatThrownBy(() -> PoseCsv.read(zero, 1 << 16)).isInstanceOf(InputException.class)
                    .hasMessageContaining("/dev/zero: holds more than 64 KiB");
        }
        Files.write(f, (PoseCsv.HEADER + "\n0,0,0,,,,,,,,\n\u00ff\n").getBytes(java.nio.charset.StandardCharsets.ISO_8859_1));
        assertThatThrownBy(() -> PoseCsv.read(f)).isInstanceOf(InputException.class).hasMessageContaining("not UTF-8");
    }
}
