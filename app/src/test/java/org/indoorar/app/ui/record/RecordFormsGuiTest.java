package org.indoorar.app.ui.record;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Dimension;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import javax.swing.JFrame;
import org.assertj.swing.core.BasicRobot;
import org.assertj.swing.core.Robot;
import org.assertj.swing.edt.GuiActionRunner;
import org.assertj.swing.fixture.DialogFixture;
import org.assertj.swing.fixture.FrameFixture;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The note and defect forms as an inspector uses them, with a robot that clicks and types in a
 * real window (under Xvfb; skipped without a display), against an H2 file seeded with the sample
 * campus; what is saved is read back through a second connection to the same file, as another
 * user of the database would see it.
 */
class RecordFormsGuiTest {

    /** The world point of the pick: on the wall of EV 5.101, at eye height. */
    static final Vec3 PICKED = new Vec3(298719.125, 5039497.375, 65.3);

    @TempDir
    Path dir;

    FacilityDatabase db;
    ExecutorService worker;
    RecordPane pane;
    Robot robot;
    FrameFixture window;
    final List<String> messages = Collections.synchronizedList(new ArrayList<>());
    final List<Records.Defect> added = Collections.synchronizedList(new ArrayList<>());
    final List<Boolean> onEdt = Collections.synchronizedList(new ArrayList<>());
    final List<String> signers = Collections.synchronizedList(new ArrayList<>());

    @BeforeAll
    static void look() throws Exception {
        PaneTesting.lookAndFeel();
    }

    @BeforeEach
    void open() throws Exception {
        db = PaneTesting.seeded(dir);
        worker = Executors.newSingleThreadExecutor();
        robot = BasicRobot.robotWithNewAwtHierarchy();
        robot.settings().delayBetweenEvents(10); // the default 60 ms a keystroke makes a note take seconds
        robot.settings().eventPostingDelay(20);
        JFrame frame = GuiActionRunner.execute(() -> {
            pane = new RecordPane(db, worker, "A. Inspector");
            pane.onMessage(messages::add);
            pane.onInspectorChanged(signers::add);
            pane.onDefectAdded(d -> {
                onEdt.add(EventThread.isCurrent());
                added.add(d);
            });
            JFrame f = new JFrame("IndoorAR record");
            f.setContentPane(pane);
            return f;
        });
        window = new FrameFixture(robot, frame);
        window.show(new Dimension(440, 760));
        EventThread.call(() -> {
            pane.show("EV5-101", PICKED);
            return null;
        });
        PaneTesting.await(pane, "EV5-101", () -> pane.details().isPresent());
    }

    @AfterEach
    void close() {
        if (window != null) {
            window.cleanUp();
        }
        worker.shutdownNow();
        db.close();
    }

    @Test
    void aNoteTypedInTheFormIsSavedAndSeenByAnotherUser() throws Exception {
        window.button("record.addNote").click();
        DialogFixture form = window.dialog("dialog.add-note");
        form.textBox("note.inspector").requireText("A. Inspector");
        form.button("note.save").requireDisabled(); // no note yet
        form.textBox("note.inspector").deleteText().enterText("J. Roy");
        form.textBox("note.text").enterText("Thermostat reads 2 degrees high; recalibration requested.");
        form.button("note.save").requireEnabled();
        screenshot(form, "record-note-form.png");
        form.button("note.save").click();
        PaneTesting.await(pane, "the note in the pane",
                () -> pane.details().map(d -> !d.inspections().isEmpty()).orElse(false));
        assertThat(EventThread.call(() -> PaneTesting.allText(pane)))
                .contains("Thermostat reads 2 degrees high; recalibration requested.", "J. Roy");
        try (FacilityDatabase other = FacilityDatabase.open(PaneTesting.url(dir))) {
            assertThat(other.inspections("EV5-101")).singleElement().satisfies(i -> {
                assertThat(i.inspector()).isEqualTo("J. Roy");
                assertThat(i.note()).isEqualTo("Thermostat reads 2 degrees high; recalibration requested.");
            });
        }
        assertThat(messages).anyMatch(m -> m.startsWith("Note saved on EV 5.101 Office (EV5-101) by J. Roy"));
        // the name typed is the one the next form offers
        assertThat(EventThread.call(() -> pane.inspectorName())).isEqualTo("J. Roy");
        assertThat(signers).containsExactly("J. Roy");
    }

    private static void screenshot(DialogFixture form, String file) throws Exception {
        java.awt.image.BufferedImage img = GuiActionRunner.execute(() -> {
            java.awt.Container c = ((javax.swing.JDialog) form.target()).getContentPane();
            java.awt.image.BufferedImage b = new java.awt.image.BufferedImage(c.getWidth(), c.getHeight(),
                    java.awt.image.BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = b.createGraphics();
            c.printAll(g);
            g.dispose();
            return b;
        });
        Path out = Path.of("target/screenshots").resolve(file);
        java.nio.file.Files.createDirectories(out.getParent());
        javax.imageio.ImageIO.write(img, "png", out.toFile());
    }

    @Test
    void wrappedTextInAShownWindowIsAsTallAsItsLines() throws Exception {
        EventThread.call(() -> {
            pane.show("EV5-DUCT-S1", PICKED);
            return null;
        });
        PaneTesting.await(pane, "EV5-DUCT-S1", () -> pane.details().isPresent());
        window.resizeWidthTo(380); // narrower: the texts wrap again
        Thread.sleep(200);
        PaneTesting.drain();
        EventThread.call(() -> {
            List<WrapText> texts = new ArrayList<>();
            PaneTesting.find(pane, c -> {
                if (c instanceof WrapText w && w.isShowing()) {
                    texts.add(w);
                }
                return false;
            });
            assertThat(texts).hasSizeGreaterThan(10);
            for (WrapText w : texts) {
                int lines = WrapText.wrap(w.getText(), w.getFontMetrics(w.getFont()), w.getWidth()).size();
                assertThat(w.getHeight()).as("height of '%s' at width %d", w.getText(), w.getWidth())
                        .isEqualTo(lines * w.getFontMetrics(w.getFont()).getHeight());
            }
            return null;
        });
    }

    @Test
    void aCancelledNoteSavesNothing() throws Exception {
        window.button("record.addNote").click();
        DialogFixture form = window.dialog("dialog.add-note");
        form.textBox("note.text").enterText("never mind");
        form.button("note.cancel").click();
        PaneTesting.drain();
        Thread.sleep(200);
        assertThat(db.inspections("EV5-101")).isEmpty();
    }

    @Test
    void aDefectIsSavedAtThePickedPointAndAnnouncedOnTheEventThread() throws Exception {
        window.button("record.markDefect").requireEnabled().click();
        DialogFixture form = window.dialog("dialog.mark-defect");
        form.comboBox("defect.severity").selectItem("high");
        form.textBox("defect.note").enterText("Crack in the plaster above the door frame.");
        form.textBox("defect.author").requireText("A. Inspector");
        screenshot(form, "record-defect-form.png");
        form.button("defect.save").click();
        PaneTesting.await(pane, "the defect callback", () -> !added.isEmpty());
        Records.Defect d = added.get(0);
        assertThat(d.point()).isEqualTo(PICKED);
        assertThat(d.severity()).isEqualTo("high");
        assertThat(d.elementId()).isEqualTo("EV5-101");
        assertThat(onEdt).containsExactly(true);
        assertThat(signers).isEmpty(); // the same inspector signed
        try (FacilityDatabase other = FacilityDatabase.open(PaneTesting.url(dir))) {
            assertThat(other.defects("EV5-101")).singleElement().satisfies(x -> {
                assertThat(x.id()).isEqualTo(d.id());
                assertThat(x.point()).isEqualTo(PICKED);
                assertThat(x.note()).isEqualTo("Crack in the plaster above the door frame.");
                assertThat(x.author()).isEqualTo("A. Inspector");
            });
        }
        PaneTesting.await(pane, "the defect in the pane", () -> pane.details().map(x -> x.defects().size() == 1).orElse(false));
        assertThat(EventThread.call(() -> PaneTesting.allText(pane))).contains("Crack in the plaster above the door frame.");
    }

    @Test
    void aNoteThatCannotBeSavedIsAnInlineErrorAndTheWindowStays() throws Exception {
        // another user removes the element's records between the pick and the save: the save is refused
        window.button("record.addNote").click();
        DialogFixture form = window.dialog("dialog.add-note");
        form.textBox("note.text").enterText("too late");
        db.close(); // the database goes away while the form is open
        form.button("note.save").click();
        PaneTesting.await(pane, "the error", () -> pane.bannerText() != null);
        assertThat(EventThread.call(() -> pane.bannerText())).startsWith("The note was not saved: ");
        assertThat(messages).anyMatch(m -> m.startsWith("Failed saving a note on EV5-101"));
        window.requireVisible();
        java.awt.image.BufferedImage img = GuiActionRunner.execute(() -> {
            java.awt.image.BufferedImage b = new java.awt.image.BufferedImage(pane.getWidth(), 260,
                    java.awt.image.BufferedImage.TYPE_INT_RGB);
            java.awt.Graphics2D g = b.createGraphics();
            pane.printAll(g);
            g.dispose();
            return b;
        });
        javax.imageio.ImageIO.write(img, "png", Path.of("target/screenshots/record-pane-error.png").toFile());
        db = PaneTesting.seeded(dir);
        assertThat(db.inspections("EV5-101")).isEmpty();
    }
}
