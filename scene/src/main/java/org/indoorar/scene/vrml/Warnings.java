package org.indoorar.scene.vrml;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/** What a conversion read but did not convert, in the order found; some kinds are reported once. */
final class Warnings {

    private final List<VrmlWarning> list = new ArrayList<>();
    private final Set<String> reported = new HashSet<>();

    void add(SourcePos pos, String message) {
        list.add(new VrmlWarning(pos, message));
    }

    void addAll(List<VrmlWarning> warnings) {
        list.addAll(warnings);
    }

    /** Adds the warning unless one of the same {@code key} was added before. */
    void once(String key, SourcePos pos, String message) {
        if (reported.add(key)) {
            add(pos, message);
        }
    }

    List<VrmlWarning> list() {
        return List.copyOf(list);
    }
}
