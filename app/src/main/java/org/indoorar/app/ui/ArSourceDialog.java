package org.indoorar.app.ui;

import java.awt.BorderLayout;
import java.awt.CardLayout;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Executor;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JRadioButton;
import javax.swing.JTextField;
import org.indoorar.app.campus.Campus;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.video.CameraSource;

/**
 * Start AR's question: which video to track. A webcam (its device, a resolution and frame rate
 * it really delivers, probed on a worker, and its intrinsics file; without one the dialog says to
 * calibrate it with {@code indoorar calibrate}), or a recording with its intrinsics, by default
 * the campus's walk. When there is no camera the recording is chosen; when the campus's walk has
 * not been made yet the dialog offers to make it ({@code indoorar sample walk} in a child JVM,
 * about two minutes, with progress). Event thread.
 */
public final class ArSourceDialog extends JDialog {

    private static final long serialVersionUID = 1L;
    private static final Pattern VIDEO_DEVICE = Pattern.compile("video(\\d+)");

    private final Campus campus;
    private final Executor worker;
    private final WindowSettings settings;
    private final JRadioButton useCamera = new JRadioButton("Webcam");
    private final JRadioButton useRecording = new JRadioButton("Recorded video");
    private final JComboBox<Integer> device = new JComboBox<>();
    private final JComboBox<CameraSource.Mode> mode = new JComboBox<>();
    private final JTextField cameraIntrinsics = new JTextField(28);
    private final JLabel cameraNote = new JLabel(" ");
    private final JTextField video = new JTextField(28);
    private final JTextField videoIntrinsics = new JTextField(28);
    private final JButton makeWalk = new JButton("Make the sample walk (about 2 min)");
    private final JProgressBar walkProgress = new JProgressBar(0, 1000);
    private final JLabel walkNote = new JLabel(" ");
    private final JButton ok = new JButton("Start AR");
    private final JButton cancel = new JButton("Cancel");
    private final JPanel cards = new JPanel(new CardLayout());
    private WalkMaker maker;
    private ArSource result;

    public ArSourceDialog(Window owner, Campus campus, Executor worker, WindowSettings settings) {
        super(owner, "Start AR: video source", ModalityType.APPLICATION_MODAL);
        EventThread.check();
        this.campus = campus;
        this.worker = worker;
        this.settings = settings;
        setName("arSourceDialog");
        useCamera.setName("useCamera");
        useRecording.setName("useRecording");
        device.setName("cameraDevice");
        mode.setName("cameraMode");
        cameraIntrinsics.setName("cameraIntrinsics");
        video.setName("videoFile");
        videoIntrinsics.setName("videoIntrinsics");
        makeWalk.setName("makeWalk");
        ok.setName("arSourceOk");
        cancel.setName("arSourceCancel");
        ButtonGroup g = new ButtonGroup();
        g.add(useCamera);
        g.add(useRecording);

        List<Integer> devices = videoDevices();
        devices.forEach(device::addItem);
        mode.setRenderer(new javax.swing.DefaultListCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object v, int i,
                                                                   boolean s, boolean f) {
                String text = v instanceof CameraSource.Mode m
                        ? m.width() + "x" + m.height() + " at " + fmt(m.fps()) + " fps" : "the camera's default";
                return super.getListCellRendererComponent(list, text, i, s, f);
            }
        });

        JPanel camPanel = new JPanel(new GridBagLayout());
        int r = 0;
        row(camPanel, r++, "Device", device.getItemCount() == 0 ? new JLabel("no camera found (/dev/video*)") : device);
        row(camPanel, r++, "Resolution", mode);
        row(camPanel, r++, "Intrinsics", withBrowse(cameraIntrinsics, false));
        row(camPanel, r++, null, cameraNote);
        JPanel recPanel = new JPanel(new GridBagLayout());
        r = 0;
        row(recPanel, r++, "Video (MJPEG AVI)", withBrowse(video, false));
        row(recPanel, r++, "Intrinsics", withBrowse(videoIntrinsics, false));
        JPanel walkRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 0, 0));
        walkRow.add(makeWalk);
        row(recPanel, r++, null, walkRow);
        walkProgress.setVisible(false);
        row(recPanel, r++, null, walkProgress);
        row(recPanel, r++, null, walkNote);
        cards.add(camPanel, "camera");
        cards.add(recPanel, "recording");

        JPanel choose = new JPanel(new FlowLayout(FlowLayout.LEFT));
        choose.add(useCamera);
        choose.add(useRecording);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(cancel);
        buttons.add(ok);
        JPanel content = new JPanel(new BorderLayout(0, 6));
        content.setBorder(BorderFactory.createEmptyBorder(10, 12, 10, 12));
        content.add(choose, BorderLayout.NORTH);
        content.add(cards, BorderLayout.CENTER);
        content.add(buttons, BorderLayout.SOUTH);
        setContentPane(content);
        getRootPane().setDefaultButton(ok);

        // defaults: the campus's walk and camera; the intrinsics remembered for the webcam
        campus.walkIfPresent().or(() -> Optional.ofNullable(campus.walk())).ifPresent(p -> video.setText(p.toString()));
        campus.cameraIfPresent().ifPresent(p -> videoIntrinsics.setText(p.toString()));
        settings.text("ar.camera.intrinsics").ifPresent(cameraIntrinsics::setText);
        settings.text("ar.video").filter(v -> Files.isRegularFile(Path.of(v))).ifPresent(video::setText);
        settings.text("ar.video.intrinsics").filter(v -> Files.isRegularFile(Path.of(v)))
                .ifPresent(videoIntrinsics::setText);
        boolean camera = !devices.isEmpty() && "camera".equals(settings.text("ar.source").orElse(""));
        (camera ? useCamera : useRecording).setSelected(true);
        useCamera.setEnabled(!devices.isEmpty());
        showCard();

        useCamera.addActionListener(e -> showCard());
        useRecording.addActionListener(e -> showCard());
        device.addActionListener(e -> probe());
        cameraIntrinsics.getDocument().addDocumentListener(Docs.onChange(this::updateNotes));
        video.getDocument().addDocumentListener(Docs.onChange(this::updateNotes));
        makeWalk.addActionListener(e -> makeWalk());
        ok.addActionListener(e -> accept());
        cancel.addActionListener(e -> {
            if (maker != null) {
                maker.cancel();
            }
            result = null;
            dispose();
        });
        if (!devices.isEmpty()) {
            probe();
        }
        updateNotes();
        pack();
        setLocationRelativeTo(owner);
    }

    /** Shows the dialog (modal) and returns the chosen source, or empty when cancelled. */
    public Optional<ArSource> choose() {
        EventThread.check();
        setVisible(true);
        return Optional.ofNullable(result);
    }

    /** The camera indices of the V4L2 capture devices, /dev/video0.., in order. */
    static List<Integer> videoDevices() {
        List<Integer> out = new ArrayList<>();
        Path dev = Path.of("/dev");
        if (!Files.isDirectory(dev)) {
            return out;
        }
        try (var s = Files.list(dev)) {
            s.forEach(p -> {
                Matcher m = VIDEO_DEVICE.matcher(p.getFileName().toString());
                if (m.matches()) {
                    out.add(Integer.parseInt(m.group(1)));
                }
            });
        } catch (IOException e) {
            return out;
        }
        out.sort(null);
        return out;
    }

    private void showCard() {
        ((CardLayout) cards.getLayout()).show(cards, useCamera.isSelected() ? "camera" : "recording");
        updateNotes();
    }

    private void updateNotes() {
        String k = cameraIntrinsics.getText().strip();
        if (k.isEmpty() || !Files.isRegularFile(Path.of(k))) {
            cameraNote.setText("<html>This camera needs calibrating: print a chessboard and run<br>"
                    + "<code>indoorar calibrate --help</code>, then choose the intrinsics file it writes.</html>");
        } else {
            cameraNote.setText(" ");
        }
        boolean walkMissing = campus.walk() != null && !Files.isRegularFile(campus.walk())
                && (video.getText().isBlank() || Path.of(video.getText().strip()).equals(campus.walk()));
        makeWalk.setVisible(walkMissing && maker == null);
        if (walkMissing && maker == null) {
            walkNote.setText("The campus's walk video has not been made yet.");
        }
        ok.setEnabled(maker == null);
        pack();
    }

    /** Probes the chosen camera's modes on the worker (opening a camera can take a second). */
    private void probe() {
        Integer idx = (Integer) device.getSelectedItem();
        if (idx == null) {
            return;
        }
        mode.removeAllItems();
        cameraNote.setText("asking camera " + idx + " for its modes...");
        worker.execute(() -> {
            List<CameraSource.Mode> modes;
            String error = null;
            try {
                modes = CameraSource.probeModes(idx, CameraSource.COMMON_MODES);
            } catch (RuntimeException e) {
                modes = List.of();
                error = e.getMessage();
            }
            List<CameraSource.Mode> found = modes;
            String err = error;
            EventThread.run(() -> {
                mode.removeAllItems();
                found.forEach(mode::addItem);
                if (err != null) {
                    cameraNote.setText("camera " + idx + ": " + err);
                } else {
                    updateNotes();
                }
                pack();
            });
        });
    }

    private void makeWalk() {
        maker = new WalkMaker(campus.folder(), null, null);
        WalkMaker m = maker;
        makeWalk.setVisible(false);
        walkProgress.setVisible(true);
        walkProgress.setIndeterminate(true);
        walkNote.setText("rendering the walk...");
        ok.setEnabled(false);
        pack();
        worker.execute(() -> {
            int code;
            String last;
            try {
                String[] lastLine = {""};
                code = m.run(l -> {
                    lastLine[0] = l;
                    EventThread.run(() -> walkNote.setText(l));
                }, f -> EventThread.run(() -> {
                    if (f >= 0) {
                        walkProgress.setIndeterminate(false);
                        walkProgress.setValue((int) Math.round(f * 1000));
                    }
                }));
                last = lastLine[0];
            } catch (IOException e) {
                code = 1;
                last = e.getMessage();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                code = 1;
                last = "interrupted";
            }
            int exit = code;
            String msg = last;
            EventThread.run(() -> {
                maker = null;
                walkProgress.setVisible(false);
                if (exit == 0 && Files.isRegularFile(campus.walk())) {
                    video.setText(campus.walk().toString());
                    walkNote.setText("the walk is ready: " + campus.walk().getFileName());
                } else {
                    walkNote.setText("the walk was not made: " + msg);
                }
                updateNotes();
            });
        });
    }

    private void accept() {
        if (useCamera.isSelected()) {
            Integer idx = (Integer) device.getSelectedItem();
            Path k = pathOf(cameraIntrinsics);
            if (idx == null) {
                walkNote.setText("no camera to use");
                return;
            }
            if (k == null) {
                updateNotes();
                return;
            }
            CameraSource.Mode m = (CameraSource.Mode) mode.getSelectedItem();
            CameraSource.Settings s = CameraSource.Settings.of(idx).withReopen(Duration.ofMillis(500), Duration.ofSeconds(5));
            String text = "camera " + idx;
            if (m != null) {
                s = s.withResolution(m.width(), m.height()).withFps(m.fps());
                text += ", " + m.width() + "x" + m.height() + " at " + fmt(m.fps()) + " fps";
            }
            settings.setText("ar.source", "camera");
            settings.setText("ar.camera.intrinsics", k.toString());
            result = new ArSource(new SessionSource.Camera(s), k, text);
        } else {
            Path v = pathOf(video);
            Path k = pathOf(videoIntrinsics);
            if (v == null || k == null) {
                walkNote.setText(v == null ? "choose a video file that exists" : "choose the video's intrinsics file");
                pack();
                return;
            }
            settings.setText("ar.source", "recording");
            settings.setText("ar.video", v.toString());
            settings.setText("ar.video.intrinsics", k.toString());
            result = ArSource.recording(v, k);
        }
        dispose();
    }

    private static Path pathOf(JTextField f) {
        String t = f.getText().strip();
        if (t.isEmpty()) {
            return null;
        }
        Path p = Path.of(t);
        return Files.isRegularFile(p) ? p : null;
    }

    private JComponent withBrowse(JTextField field, boolean folder) {
        JPanel p = new JPanel(new BorderLayout(4, 0));
        p.add(field, BorderLayout.CENTER);
        JButton b = new JButton("Browse...");
        b.addActionListener(e -> {
            JFileChooser fc = new JFileChooser(field.getText().isBlank() ? campus.folder().toFile()
                    : Path.of(field.getText().strip()).toAbsolutePath().getParent().toFile());
            fc.setFileSelectionMode(folder ? JFileChooser.DIRECTORIES_ONLY : JFileChooser.FILES_ONLY);
            if (fc.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
                field.setText(fc.getSelectedFile().toString());
            }
        });
        p.add(b, BorderLayout.EAST);
        return p;
    }

    private static void row(JPanel p, int row, String label, JComponent c) {
        GridBagConstraints g = new GridBagConstraints();
        g.gridy = row;
        g.insets = new Insets(3, 0, 3, 6);
        g.anchor = GridBagConstraints.WEST;
        if (label != null) {
            g.gridx = 0;
            p.add(new JLabel(label), g);
        }
        g.gridx = 1;
        g.weightx = 1;
        g.fill = GridBagConstraints.HORIZONTAL;
        p.add(c, g);
    }

    private static String fmt(double fps) {
        return fps == Math.rint(fps) ? Long.toString((long) fps) : Double.toString(fps);
    }

    /** A document listener from a runnable. */
    static final class Docs {
        private Docs() {
        }

        static javax.swing.event.DocumentListener onChange(Runnable r) {
            return new javax.swing.event.DocumentListener() {
                @Override
                public void insertUpdate(javax.swing.event.DocumentEvent e) {
                    r.run();
                }

                @Override
                public void removeUpdate(javax.swing.event.DocumentEvent e) {
                    r.run();
                }

                @Override
                public void changedUpdate(javax.swing.event.DocumentEvent e) {
                    r.run();
                }
            };
        }
    }
}
