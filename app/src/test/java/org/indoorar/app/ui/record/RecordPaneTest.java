package org.indoorar.app.ui.record;

import static org.assertj.core.api.Assertions.assertThat;
import static org.indoorar.app.ui.record.PaneTesting.allText;
import static org.indoorar.app.ui.record.PaneTesting.await;
import static org.indoorar.app.ui.record.PaneTesting.named;

import java.io.IOException;
import java.net.URI;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Deque;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.RejectedExecutionException;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import org.indoorar.app.ui.EventThread;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The record pane against a real H2 file seeded with the sample campus's records, without a
 * window (components need no display; the forms, which do, are in {@link RecordFormsGuiTest}).
 */
class RecordPaneTest {

    @TempDir
    Path dir;

    FacilityDatabase db;
    ExecutorService worker;
    RecordPane pane;
    final List<String> messages = Collections.synchronizedList(new ArrayList<>());

    @BeforeAll
    static void look() throws Exception {
        PaneTesting.lookAndFeel();
    }

    @BeforeEach
    void open() throws Exception {
        db = PaneTesting.seeded(dir);
        worker = Executors.newSingleThreadExecutor();
        pane = EventThread.call(() -> {
            RecordPane p = new RecordPane(db, worker, "A. Inspector");
            p.onMessage(messages::add);
            return p;
        });
    }

    @AfterEach
    void close() {
        worker.shutdownNow();
        db.close();
    }

    @Test
    void beforeAPickItSaysHowToPick() throws Exception {
        assertThat(EventThread.call(() -> pane.messageText())).isEqualTo(RecordPane.EMPTY_TEXT);
        assertThat(EventThread.call(() -> named(pane, "record.addNote", JButton.class).orElseThrow().isEnabled()))
                .isFalse();
    }

    @Test
    void aRoomShowsItsNumberOccupantHoursAndStatus() throws Exception {
        EventThread.call(() -> {
            pane.show("EV5-101", null);
            return null;
        });
        await(pane, "the record of EV5-101", () -> pane.details().isPresent());
        String text = EventThread.call(() -> allText(pane));
        // rooms.csv: EV5-101,EV 5.101,Office,Prof. Marie Gagnon,Mon 10:00-12:00; Thu 14:00-15:30,available
        assertThat(EventThread.call(() -> named(pane, "record.room.number", WrapText.class).orElseThrow().getText()))
                .isEqualTo("EV 5.101");
        assertThat(EventThread.call(() -> named(pane, "record.room.occupant", WrapText.class).orElseThrow().getText()))
                .isEqualTo("Prof. Marie Gagnon");
        assertThat(text).contains("EV 5.101 Office", "Room", "EV5-101", "Mon 10:00-12:00; Thu 14:00-15:30", "available");
        // elements.csv: area_m2=28.7; number and use are not repeated under the room's own rows
        assertThat(text).contains("Area (m\u00b2)", "28.7").doesNotContain("Use\n");
        assertThat(text.split("EV 5\\.101\n", -1)).hasSize(2);
        assertThat(EventThread.call(() -> named(pane, "record.addNote", JButton.class).orElseThrow().isEnabled())).isTrue();
        // no picked point: no defect can be placed
        assertThat(EventThread.call(() -> named(pane, "record.markDefect", JButton.class).orElseThrow().isEnabled()))
                .isFalse();
    }

    @Test
    void aDuctShowsItsInstructionsAsAChecklistAndItsDocuments() throws Exception {
        List<String> steps = Files.readAllLines(PaneTesting.sample().recordsIfPresent().orElseThrow()
                .resolve("instructions.csv")).stream().filter(l -> l.startsWith("EV5-DUCT-S1,")).toList();
        assertThat(steps).hasSize(4);
        EventThread.call(() -> {
            pane.show("EV5-DUCT-S1", new org.indoorar.common.geom.Vec3(298717.0, 5039502.0, 66.4));
            return null;
        });
        await(pane, "the record of EV5-DUCT-S1", () -> pane.details().isPresent());
        String text = EventThread.call(() -> allText(pane));
        assertThat(text).contains("Task instructions", "0 of 4 done",
                "1. Lift the ceiling tile under the duct next to the nearest diffuser",
                "Supply air duct S1: data sheet", "documents/EV5-DUCT-S1.md",
                "Picked at E 298717.000  N 5039502.000  H 66.400");
        // ticking a step counts it, and the tick survives picking another element and coming back
        EventThread.call(() -> {
            named(pane, "record.step.2", JCheckBox.class).orElseThrow().doClick(0);
            return null;
        });
        assertThat(EventThread.call(() -> allText(pane))).contains("1 of 4 done");
        EventThread.call(() -> {
            pane.show("EV5-101", null);
            return null;
        });
        await(pane, "EV5-101", () -> pane.details().map(d -> d.element().id().equals("EV5-101")).orElse(false));
        EventThread.call(() -> {
            pane.show("EV5-DUCT-S1", null);
            return null;
        });
        await(pane, "EV5-DUCT-S1 again", () -> pane.details().map(d -> d.element().id().equals("EV5-DUCT-S1")).orElse(false));
        assertThat(EventThread.call(() -> named(pane, "record.step.2", JCheckBox.class).orElseThrow().isSelected())).isTrue();
        assertThat(EventThread.call(() -> named(pane, "record.step.1", JCheckBox.class).orElseThrow().isSelected())).isFalse();
        assertThat(EventThread.call(() -> allText(pane))).contains("1 of 4 done");
    }

    /** An executor that runs nothing until told: the test decides which response comes first. */
    static final class HeldExecutor implements java.util.concurrent.Executor {
        final Deque<Runnable> held = new ArrayDeque<>();

        @Override
        public synchronized void execute(Runnable r) {
            held.add(r);
        }

        synchronized Runnable takeFirst() {
            return held.removeFirst();
        }

        synchronized Runnable takeLast() {
            return held.removeLast();
        }

        synchronized int size() {
            return held.size();
        }
    }

    @Test
    void pickingAThenBShowsBEvenWhenAAnswersLast() throws Exception {
        HeldExecutor slow = new HeldExecutor();
        RecordPane p = EventThread.call(() -> new RecordPane(db, slow, "A. Inspector"));
        EventThread.call(() -> {
            p.show("EV5-101", null);
            p.show("EV5-103", null);
            // while loading: the indicator, and the id that is coming
            assertThat(p.messageText()).startsWith("Loading the record of EV5-103");
            assertThat(named(p, "record.loading", javax.swing.JProgressBar.class).orElseThrow().isVisible()).isTrue();
            return null;
        });
        assertThat(slow.size()).isEqualTo(2);
        Runnable a = slow.takeFirst();
        Runnable b = slow.takeLast();
        b.run(); // B's record arrives first...
        await(p, "B", () -> p.details().isPresent());
        a.run(); // ...then A's, late: dropped
        PaneTesting.drain();
        assertThat(EventThread.call(() -> p.details().orElseThrow().element().id())).isEqualTo("EV5-103");
        String text = EventThread.call(() -> allText(p));
        assertThat(text).contains("EV 5.103", "Robotics and Vision Laboratory").doesNotContain("Prof. Marie Gagnon");
    }

    @Test
    void aMissingElementSaysThereIsNoRecord() throws Exception {
        EventThread.call(() -> {
            pane.show("EV5-NO-SUCH-ROOM", null);
            return null;
        });
        await(pane, "the no-record message", () -> pane.messageText() != null && pane.messageText().startsWith("No record"));
        assertThat(EventThread.call(() -> pane.messageText()))
                .startsWith("No record for 'EV5-NO-SUCH-ROOM': the facility database has no element with this id");
        assertThat(messages).anyMatch(m -> m.startsWith("No record for 'EV5-NO-SUCH-ROOM'"));
        assertThat(EventThread.call(() -> named(pane, "record.addNote", JButton.class).orElseThrow().isEnabled())).isFalse();
    }

    @Test
    void aDatabaseThatIsGoneIsAnInlineErrorWithRetry() throws Exception {
        db.close(); // the connection is lost: every call fails
        EventThread.call(() -> {
            pane.show("EV5-101", null);
            return null;
        });
        await(pane, "the error", () -> pane.messageText() != null && pane.messageText().startsWith("Could not read"));
        assertThat(EventThread.call(() -> named(pane, "record.retry", JButton.class).orElseThrow().isVisible())).isTrue();
        assertThat(messages).anyMatch(m -> m.startsWith("Failed reading the record of EV5-101: "));
        db = PaneTesting.seeded(dir); // for @AfterEach
    }

    @Test
    void aStoppedWorkerIsAnInlineErrorNotAnException() throws Exception {
        java.util.concurrent.Executor refusing = r -> {
            throw new RejectedExecutionException("stopped");
        };
        RecordPane p = EventThread.call(() -> {
            RecordPane x = new RecordPane(db, refusing, null);
            x.onMessage(messages::add);
            x.show("EV5-101", null);
            return x;
        });
        assertThat(EventThread.call(() -> p.messageText())).contains("the database worker has stopped");
        assertThat(EventThread.call(() -> p.inspectorName())).isNotBlank(); // null: the login name
    }

    @Test
    void aNoteOfAnotherUserAppearsOnRefreshNewestFirst() throws Exception {
        EventThread.call(() -> {
            pane.show("EV5-105", null);
            return null;
        });
        await(pane, "EV5-105", () -> pane.details().isPresent());
        try (FacilityDatabase other = FacilityDatabase.open(PaneTesting.url(dir))) {
            other.addInspection("EV5-105", "B. Colleague", "first: radiator valve stiff");
            Thread.sleep(5); // the newer note has a later time
            other.addInspection("EV5-105", "C. Colleague", "second: valve freed");
        }
        EventThread.call(() -> {
            pane.refresh();
            return null;
        });
        await(pane, "two inspections", () -> pane.details().map(d -> d.inspections().size() == 2).orElse(false));
        String text = EventThread.call(() -> allText(pane));
        assertThat(text).contains("Inspections").containsSubsequence("second: valve freed", "first: radiator valve stiff");
        assertThat(text).contains("C. Colleague");
    }

    /** Records what it was asked to open; says "cannot" when told to. */
    static final class FakeOpener implements DocumentOpener {
        final List<Object> asked = Collections.synchronizedList(new ArrayList<>());
        volatile boolean can = true;

        @Override
        public boolean open(Path file) {
            asked.add(file);
            return can;
        }

        @Override
        public boolean browse(URI link) {
            asked.add(link);
            return can;
        }
    }

    @Test
    void aStoredDocumentIsWrittenToATemporaryFileAndOpened() throws Exception {
        byte[] content = "%PDF-1.4 pretend drawing\n".getBytes(StandardCharsets.US_ASCII);
        long id = db.addStoredDocument("EV5-107", "Floor drawing", "drawing", "../EV5 107 drawing.pdf", content);
        FakeOpener opener = new FakeOpener();
        EventThread.call(() -> {
            pane.opener = opener;
            pane.show("EV5-107", null);
            return null;
        });
        await(pane, "EV5-107", () -> pane.details().isPresent());
        EventThread.call(() -> {
            named(pane, "record.document." + id, JButton.class).orElseThrow().doClick(0);
            return null;
        });
        await(pane, "the open", () -> !opener.asked.isEmpty());
        Path file = (Path) opener.asked.get(0);
        assertThat(file.getFileName().toString()).isEqualTo("EV5 107 drawing.pdf"); // no "..": its own folder
        assertThat(Files.readAllBytes(file)).isEqualTo(content);
        await(pane, "the message", () -> messages.contains("Opened Floor drawing."));
        Files.delete(file);
        Files.delete(file.getParent());
    }

    @Test
    void aLinkedFileIsFoundBesideTheCampusAndItsPathShownWhenTheDesktopCannotOpenIt() throws Exception {
        Path campus = PaneTesting.sample().folder();
        FakeOpener opener = new FakeOpener();
        opener.can = false;
        EventThread.call(() -> {
            pane.opener = opener;
            pane.setDocumentFolder(campus);
            pane.show("EV5-DUCT-R1", null);
            return null;
        });
        await(pane, "EV5-DUCT-R1", () -> pane.details().isPresent());
        Records.Document sheet = EventThread.call(() -> pane.details().orElseThrow().documents().stream()
                .filter(d -> d.title().startsWith("Return air duct R1")).findFirst().orElseThrow());
        EventThread.call(() -> {
            named(pane, "record.document." + sheet.id(), JButton.class).orElseThrow().doClick(0);
            return null;
        });
        await(pane, "the notice", () -> pane.bannerText() != null);
        Path expected = campus.resolve("documents/EV5-DUCT-R1.md").normalize();
        assertThat(opener.asked).containsExactly(expected);
        assertThat(EventThread.call(() -> pane.bannerText())).contains(expected.toString());
    }

    @Test
    void aLinkToAMissingFileIsAnInlineError() throws Exception {
        EventThread.call(() -> {
            pane.opener = new FakeOpener();
            pane.setDocumentFolder(dir); // not the campus: documents/ is not there
            pane.show("EV5-DUCT-R1", null);
            return null;
        });
        await(pane, "EV5-DUCT-R1", () -> pane.details().isPresent());
        EventThread.call(() -> {
            long id = pane.details().orElseThrow().documents().get(0).id();
            named(pane, "record.document." + id, JButton.class).orElseThrow().doClick(0);
            return null;
        });
        await(pane, "the error", () -> pane.bannerText() != null);
        assertThat(EventThread.call(() -> pane.bannerText())).startsWith("Could not open").contains("no file");
    }

    @Test
    void aNameThatLooksLikeHtmlIsShownAsText() throws Exception {
        Records.Element e = db.element("EV5-101").orElseThrow();
        db.saveElement(e.withName("<html><b>Office</b><img src='http://example.invalid/x.png'>"));
        EventThread.call(() -> {
            pane.show("EV5-101", null);
            return null;
        });
        await(pane, "EV5-101", () -> pane.details().isPresent());
        EventThread.call(() -> {
            javax.swing.JLabel title = named(pane, "record.title", javax.swing.JLabel.class).orElseThrow();
            assertThat(title.getText()).isEqualTo("<html><b>Office</b><img src='http://example.invalid/x.png'>");
            // Swing keeps the HTML view of a label that renders HTML under this client property
            assertThat(title.getClientProperty("html")).isNull();
            return null;
        });
    }

    @Test
    void aLongHistoryShowsTheNewestAndSaysHowManyMore() throws Exception {
        int n = RecordPane.MAX_SHOWN + 7;
        for (int i = 0; i < n; i++) {
            db.addInspection("EV5-109", "A. Inspector", "round " + i);
        }
        EventThread.call(() -> {
            pane.show("EV5-109", null);
            return null;
        });
        await(pane, "EV5-109", () -> pane.details().isPresent());
        String text = EventThread.call(() -> allText(pane));
        assertThat(text).contains("and 7 older inspections", "round " + (n - 1)).doesNotContain("round 0\n");
        assertThat(text.lines().filter(l -> l.startsWith("round ")).count()).isEqualTo(RecordPane.MAX_SHOWN);
    }

    @Test
    void aLongRecordStillBeingBuiltGivesWayToTheNextPick() throws Exception {
        for (int i = 0; i < RecordPane.MAX_SHOWN; i++) {
            db.addInspection("EV5-111", "A. Inspector", "long history " + i);
            db.addDefect("EV5-111", new org.indoorar.common.geom.Vec3(298700 + i, 5039500, 64), "low", "long defect " + i, "A");
        }
        HeldExecutor held = new HeldExecutor();
        RecordPane p = EventThread.call(() -> new RecordPane(db, held, "A. Inspector"));
        EventThread.call(() -> {
            p.sliceNanos = 0; // one part an event: the next pick surely comes between two slices
            p.show("EV5-111", null);
            return null;
        });
        held.takeFirst().run(); // EV5-111's record is read; its slices are queued on the event thread...
        EventThread.run(() -> p.show("EV5-113", null)); // ...and the next pick comes in among them
        PaneTesting.await(p, "the second read", () -> held.size() == 1);
        held.takeFirst().run();
        await(p, "EV5-113", () -> p.details().isPresent());
        PaneTesting.drain();
        Thread.sleep(100);
        PaneTesting.drain();
        assertThat(EventThread.call(() -> p.details().orElseThrow().element().id())).isEqualTo("EV5-113");
        assertThat(EventThread.call(() -> allText(p))).doesNotContain("long history", "long defect");
    }

    @Test
    void attributeKeysReadAsWords() {
        assertThat(RecordPane.attributeLabel("area_m2")).isEqualTo("Area (m\u00b2)");
        assertThat(RecordPane.attributeLabel("fire_rating")).isEqualTo("Fire rating");
        assertThat(RecordPane.attributeLabel("width_m")).isEqualTo("Width (m)");
        assertThat(RecordPane.attributeLabel("use")).isEqualTo("Use");
        assertThat(RecordPane.attributeLabel("airflow_l_s")).isEqualTo("Airflow (l/s)");
        assertThat(RecordPane.attributeLabel("m")).isEqualTo("M");
    }

    @Test
    void theTemporaryFileNameCannotLeaveItsFolder() throws IOException {
        Records.Document d = new Records.Document(7, "X", "t", null, null, "/etc/passwd", true);
        Path f = RecordPane.tempFile(d, new byte[] {1});
        assertThat(f.getFileName().toString()).isEqualTo("passwd");
        assertThat(f.getParent().getFileName().toString()).startsWith("indoorar-document-");
        Files.delete(f);
        Files.delete(f.getParent());
    }
}
