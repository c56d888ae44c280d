package org.indoorar.markers.sheet;

import java.nio.file.Path;
import org.indoorar.common.error.InputException;

/** One or more markers of a library are too large for the paper (each named, with by how much). */
public final class SheetDoesNotFit extends InputException {
    private static final long serialVersionUID = 1L;

    public SheetDoesNotFit(Path library, String problem) {
        super(library, problem);
    }
}
