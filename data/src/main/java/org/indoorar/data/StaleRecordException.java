package org.indoorar.data;

import org.indoorar.common.error.InputException;

/**
 * A save refused by optimistic concurrency: the record was changed by someone else since it was
 * read (its version moved on), or it was deleted. Nothing was written; read it again, redo the
 * edit on what is there now, and save that.
 */
public final class StaleRecordException extends InputException {
    private static final long serialVersionUID = 1L;

    private final String table;
    private final String id;
    private final long readVersion;
    private final long currentVersion;

    public StaleRecordException(String table, String id, long readVersion, long currentVersion) {
        super(message(table, id, readVersion, currentVersion), null);
        this.table = table;
        this.id = id;
        this.readVersion = readVersion;
        this.currentVersion = currentVersion;
    }

    private static String message(String table, String id, long readVersion, long currentVersion) {
        String what = table.endsWith("s") ? table.substring(0, table.length() - 1) : table;
        if (currentVersion < 0) {
            return what + " '" + id + "' was deleted by someone else since it was read; nothing was saved";
        }
        return what + " '" + id + "' was changed by someone else since it was read (read version " + readVersion
                + ", now version " + currentVersion + "); nothing was saved: read it again and redo the edit";
    }

    public String table() {
        return table;
    }

    public String id() {
        return id;
    }

    public long readVersion() {
        return readVersion;
    }

    /** The version the record has now, or -1 when it is gone. */
    public long currentVersion() {
        return currentVersion;
    }
}
