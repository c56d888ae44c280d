package org.indoorar.scene.vrml.parse;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.scene.vrml.SourcePos;

/**
 * Expands PROTO instances: an instance becomes a copy of the first node of the PROTO's body, with
 * each {@code IS} field replaced by the instance's value (or the interface's default). Nodes the
 * body shares through DEF/USE stay shared within the copy; values from outside the PROTO (nodes
 * given as field values) are shared, not copied. An EXTERNPROTO instance is an empty Group.
 */
final class ProtoExpansion {

    private ProtoExpansion() {
    }

    /** The node an instance of {@code proto} with the field values of {@code instance} stands for. */
    static VrmlNode instantiate(Proto proto, VrmlNode instance, SourcePos at) {
        if (proto.external()) {
            return new VrmlNode(NodeTypes.builtIn("Group"), at);
        }
        Map<String, Object> actual = new HashMap<>(proto.defaults());
        actual.putAll(instance.fields());
        return copy(proto.body().get(0), actual, new IdentityHashMap<>());
    }

    private static VrmlNode copy(VrmlNode n, Map<String, Object> actual, IdentityHashMap<VrmlNode, VrmlNode> done) {
        VrmlNode c = done.get(n);
        if (c != null) {
            return c;
        }
        c = new VrmlNode(n.type(), n.pos());
        done.put(n, c);
        for (Map.Entry<String, Object> e : n.fields().entrySet()) {
            c.set(e.getKey(), copyValue(e.getValue(), actual, done));
        }
        return c;
    }

    private static Object copyValue(Object v, Map<String, Object> actual, IdentityHashMap<VrmlNode, VrmlNode> done) {
        if (v instanceof IsRef ref) {
            // Values from outside the PROTO (including nodes) are shared, not copied.
            return actual.get(ref.name());
        }
        if (v instanceof VrmlNode n) {
            return copy(n, actual, done);
        }
        if (v instanceof List<?> l && !l.isEmpty() && l.get(0) instanceof VrmlNode) {
            List<VrmlNode> out = new ArrayList<>(l.size());
            for (Object o : l) {
                out.add(copy((VrmlNode) o, actual, done));
            }
            return List.copyOf(out);
        }
        return v;
    }
}
