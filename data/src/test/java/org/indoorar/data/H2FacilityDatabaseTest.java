package org.indoorar.data;

import java.nio.file.Path;

/** The facility database on an H2 file database (the default). */
class H2FacilityDatabaseTest extends FacilityDatabaseContract {
    private int n;

    @Override
    String newUrl() {
        return FacilityDatabase.fileUrl(tmp.resolve("db" + (n++)).resolve(FacilityDatabase.FILE_NAME));
    }

    static Path file(Path dir) {
        return dir.resolve(FacilityDatabase.FILE_NAME + ".mv.db");
    }
}
