package org.indoorar.data;

/**
 * A child process for {@link KilledWriterTest}: opens the file database given, then records
 * inspections one transaction at a time and prints the note of each once its commit returned,
 * until it is killed.
 */
public final class KilledWriter {

    private KilledWriter() {
    }

    public static void main(String[] args) {
        try (FacilityDatabase db = FacilityDatabase.open(args[0], null, null, true)) {
            if (db.element("DUCT_S1").isEmpty()) {
                db.importFolder(java.nio.file.Path.of(args[1]));
            }
            System.out.println("READY");
            System.out.flush();
            for (int i = 0; ; i++) {
                String note = args[2] + " note " + i;
                db.addInspection("DUCT_S1", "writer", note);
                System.out.println(note);
                System.out.flush();
            }
        } catch (Exception e) {
            e.printStackTrace();
            System.exit(3);
        }
    }
}
