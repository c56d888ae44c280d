package org.indoorar.app.ui.record;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.util.Locale;
import java.util.Optional;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import javax.swing.JTextField;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.Records;

/**
 * The two small forms of the record pane: an inspection note and a defect. Both are modal to the
 * window and return what was entered (empty when cancelled); the pane saves it on its worker.
 * Save stays disabled while a required field is empty, so the database's own checks (an empty
 * note is refused) are not the first to say so.
 */
final class RecordDialogs {

    private RecordDialogs() {
    }

    record Note(String inspector, String text) {
    }

    record DefectInput(String severity, String note, String author) {
    }

    /** Asks for an inspection note on {@code element}. Event thread; blocks in a modal loop. */
    static Optional<Note> askNote(Component parent, String element, String inspector) {
        EventThread.check();
        JTextField who = new JTextField(inspector == null ? "" : inspector, 24);
        who.setName("note.inspector");
        JTextArea text = area("note.text");
        Form f = new Form(parent, "Add note", "Inspection note on " + element);
        f.row("Inspector", who);
        f.row("Note", new JScrollPane(text));
        f.requireText(who, text);
        f.save.setName("note.save");
        f.cancel.setName("note.cancel");
        f.show(text);
        return f.saved ? Optional.of(new Note(who.getText().strip(), text.getText().strip())) : Optional.empty();
    }

    /** Asks for a defect of {@code element} at {@code point}. Event thread; blocks in a modal loop. */
    static Optional<DefectInput> askDefect(Component parent, String element, Vec3 point, String author) {
        EventThread.check();
        JComboBox<String> severity = new JComboBox<>(Records.SEVERITIES.toArray(String[]::new));
        severity.setName("defect.severity");
        severity.setSelectedItem("medium");
        JTextArea note = area("defect.note");
        JTextField who = new JTextField(author == null ? "" : author, 24);
        who.setName("defect.author");
        Form f = new Form(parent, "Mark defect", "Defect of " + element);
        f.row("At", Widgets.label(point(point)));
        f.row("Severity", severity);
        f.row("Note", new JScrollPane(note));
        f.row("Author", who);
        f.requireText(who, note);
        f.save.setName("defect.save");
        f.cancel.setName("defect.cancel");
        f.show(note);
        return f.saved ? Optional.of(new DefectInput((String) severity.getSelectedItem(), note.getText().strip(),
                who.getText().strip())) : Optional.empty();
    }

    /** A world point as the inspector reads it: easting, northing, height in metres. */
    static String point(Vec3 p) {
        return String.format(Locale.ROOT, "E %.3f  N %.3f  H %.3f", p.x(), p.y(), p.z());
    }

    private static JTextArea area(String name) {
        JTextArea a = new JTextArea(5, 32);
        a.setName(name);
        a.setLineWrap(true);
        a.setWrapStyleWord(true);
        // Tab moves on, as in the other fields, rather than typing a tab into the note
        a.setFocusTraversalKeys(java.awt.KeyboardFocusManager.FORWARD_TRAVERSAL_KEYS, null);
        a.setFocusTraversalKeys(java.awt.KeyboardFocusManager.BACKWARD_TRAVERSAL_KEYS, null);
        return a;
    }

    /** A modal form: a heading, label/field rows, Save and Cancel. */
    private static final class Form {
        final JDialog dialog;
        final JPanel rows = new JPanel(new GridBagLayout());
        final JButton save = new JButton("Save");
        final JButton cancel = new JButton("Cancel");
        int row;
        boolean saved;

        Form(Component parent, String title, String heading) {
            Window owner = parent == null ? null : SwingUtilities.getWindowAncestor(parent);
            dialog = new JDialog(owner, title, java.awt.Dialog.ModalityType.DOCUMENT_MODAL);
            dialog.setName("dialog." + title.toLowerCase(Locale.ROOT).replace(' ', '-'));
            JPanel content = new JPanel(new BorderLayout(0, 10));
            content.setBorder(BorderFactory.createEmptyBorder(14, 16, 12, 16));
            JLabel h = Widgets.label(heading);
            h.setFont(h.getFont().deriveFont(java.awt.Font.BOLD));
            content.add(h, BorderLayout.NORTH);
            content.add(rows, BorderLayout.CENTER);
            JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 0));
            buttons.add(cancel);
            buttons.add(save);
            content.add(buttons, BorderLayout.SOUTH);
            dialog.setContentPane(content);
            dialog.getRootPane().setDefaultButton(save);
            save.addActionListener(e -> {
                saved = true;
                dialog.dispose();
            });
            cancel.addActionListener(e -> dialog.dispose());
            dialog.getRootPane().registerKeyboardAction(e -> dialog.dispose(),
                    KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), JComponent.WHEN_IN_FOCUSED_WINDOW);
        }

        void row(String label, JComponent field) {
            GridBagConstraints l = new GridBagConstraints();
            l.gridx = 0;
            l.gridy = row;
            l.anchor = GridBagConstraints.NORTHWEST;
            l.insets = new Insets(4, 0, 4, 10);
            rows.add(new JLabel(label), l);
            GridBagConstraints c = new GridBagConstraints();
            c.gridx = 1;
            c.gridy = row++;
            c.weightx = 1;
            c.fill = GridBagConstraints.HORIZONTAL;
            c.insets = new Insets(4, 0, 4, 0);
            rows.add(field, c);
        }

        /** Save is enabled only while every one of {@code fields} holds some text. */
        void requireText(javax.swing.text.JTextComponent... fields) {
            Runnable check = () -> {
                boolean ok = true;
                for (javax.swing.text.JTextComponent f : fields) {
                    ok &= !f.getText().isBlank();
                }
                save.setEnabled(ok);
            };
            for (javax.swing.text.JTextComponent f : fields) {
                f.getDocument().addDocumentListener(new DocumentListener() {
                    @Override
                    public void insertUpdate(DocumentEvent e) {
                        check.run();
                    }

                    @Override
                    public void removeUpdate(DocumentEvent e) {
                        check.run();
                    }

                    @Override
                    public void changedUpdate(DocumentEvent e) {
                        check.run();
                    }
                });
            }
            check.run();
        }

        void show(Component focus) {
            dialog.pack();
            dialog.setLocationRelativeTo(dialog.getOwner());
            SwingUtilities.invokeLater(focus::requestFocusInWindow);
            dialog.setVisible(true); // modal: returns when closed
        }
    }
}
