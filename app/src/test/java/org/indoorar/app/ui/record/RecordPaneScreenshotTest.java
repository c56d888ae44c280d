package org.indoorar.app.ui.record;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.JScrollPane;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Pictures of the pane with a record shown, for the documentation and for a person to look at:
 * app/target/screenshots/record-pane.png (a duct: documents, instructions, a note, a defect) and
 * record-pane-room.png (a room).
 */
class RecordPaneScreenshotTest {

    @TempDir
    Path dir;

    @BeforeAll
    static void look() throws Exception {
        PaneTesting.lookAndFeel();
    }

    @Test
    void aDuctAndARoom() throws Exception {
        ExecutorService worker = Executors.newSingleThreadExecutor();
        try (FacilityDatabase db = PaneTesting.seeded(dir)) {
            db.addInspection("EV5-DUCT-S1", "M. Tremblay", "Hangers 3 and 4 checked: tight. Insulation dry.");
            Thread.sleep(5);
            db.addInspection("EV5-DUCT-S1", "A. Inspector", "Dust about 2 mm inside the neck of diffuser S03: cleaning requested.");
            db.addDefect("EV5-DUCT-S1", new Vec3(298712.406, 5039505.911, 66.35), "high",
                    "Joint between segments 2 and 3 open by about 5 mm; air leaks over room EV 5.105.", "A. Inspector");
            db.addInspection("EV5-103", "A. Inspector", "Door closer adjusted; the door latches again.");
            shoot(db, worker, "EV5-DUCT-S1", 2, "record-pane.png");
            shoot(db, worker, "EV5-103", 0, "record-pane-room.png");
            shoot(db, worker, null, 0, "record-pane-empty.png");
            shoot(db, worker, "EV5-NO-SUCH", 0, "record-pane-no-record.png");
        } finally {
            worker.shutdownNow();
        }
    }

    private static void shoot(FacilityDatabase db, ExecutorService worker, String id, int tick, String file) throws Exception {
        RecordPane pane = EventThread.call(() -> new RecordPane(db, worker, "A. Inspector"));
        JFrame frame = EventThread.call(() -> {
            JFrame f = new JFrame("record");
            f.setContentPane(pane);
            f.setSize(440, id == null || id.contains("NO-SUCH") ? 300 : 940);
            f.addNotify(); // peers without showing the frame: validate() lays it out
            f.validate();
            pane.show(id, new Vec3(298712.4, 5039505.9, 66.35));
            return f;
        });
        try {
            PaneTesting.await(pane, String.valueOf(id), () -> pane.details().isPresent()
                    || pane.messageText() != null && !pane.messageText().startsWith("Loading"));
            PaneTesting.drain(); // the relayouts that wrapped text asks for once it has its width
            EventThread.call(() -> {
                for (int i = 1; i <= tick; i++) {
                    PaneTesting.named(pane, "record.step." + i, javax.swing.JCheckBox.class).orElseThrow().doClick(0);
                }
                frame.validate(); // the first layout: wrapped text learns its width and asks for another
                return null;
            });
            PaneTesting.drain();
            BufferedImage img = EventThread.call(() -> {
                frame.validate();
                PaneTesting.find(pane, c -> c instanceof JScrollPane).map(JScrollPane.class::cast).orElseThrow()
                        .getVerticalScrollBar().setValue(0);
                frame.validate();
                BufferedImage b = new BufferedImage(pane.getWidth(), pane.getHeight(), BufferedImage.TYPE_INT_RGB);
                java.awt.Graphics2D g = b.createGraphics();
                pane.printAll(g);
                g.dispose();
                return b;
            });
            Path out = Path.of("target/screenshots").resolve(file);
            Files.createDirectories(out.getParent());
            ImageIO.write(img, "png", out.toFile());
            assertThat(img.getWidth()).isGreaterThan(300);
        } finally {
            EventThread.call(() -> {
                frame.dispose();
                return null;
            });
        }
    }
}
