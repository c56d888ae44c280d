package org.indoorar.scene.graph;

import com.jme3.scene.Spatial;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;

/**
 * Element ids on Spatials: the id linking a 3D element to its database record (the VRML DEF
 * name, which the converter writes as the glTF node name) is kept as the Spatial's user data
 * {@link #KEY}.
 */
public final class ElementIds {

    /** User-data key of the element id (a String). */
    public static final String KEY = "indoorar:elementId";

    private ElementIds() {
    }

    /** The element id set on this Spatial itself, or null. */
    public static String own(Spatial s) {
        Object v = s.getUserData(KEY);
        return v instanceof String str ? str : null;
    }

    /** Sets the element id of a Spatial. */
    public static void set(Spatial s, String id) {
        s.setUserData(KEY, id);
    }

    /** The element id of the Spatial or of its closest ancestor that has one, or null. */
    public static String of(Spatial s) {
        for (Spatial p = s; p != null; p = p.getParent()) {
            String id = own(p);
            if (id != null) {
                return id;
            }
        }
        return null;
    }

    /**
     * Tags every Spatial under {@code root} whose name is one of {@code names} (the glTF node
     * names) with that name as its element id, unless it already carries one (from the node's
     * {@code indoorar:elementId} extra). Returns the ids tagged or found.
     */
    public static List<String> tag(Spatial root, Collection<String> names) {
        java.util.Set<String> set = new java.util.HashSet<>(names);
        List<String> out = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            String existing = own(s);
            if (existing != null) {
                out.add(existing);
            } else if (s.getName() != null && set.contains(s.getName())) {
                set(s, s.getName());
                out.add(s.getName());
            }
        });
        return out;
    }

    /** The first Spatial under {@code root} (depth first) whose own element id is {@code id}, or null. */
    public static Spatial find(Spatial root, String id) {
        Spatial[] found = {null};
        root.depthFirstTraversal(s -> {
            if (found[0] == null && id.equals(own(s))) {
                found[0] = s;
            }
        });
        return found[0];
    }
}
