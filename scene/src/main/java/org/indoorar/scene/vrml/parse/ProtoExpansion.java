package org.indoorar.scene.vrml.parse;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.scene.vrml.SourcePos;
import org.indoorar.scene.vrml.VrmlException;

/**
 * Expands PROTO instances: an instance becomes a copy of the first node of the PROTO's body, with
 * each {@code IS} field replaced by the instance's value (or the interface's default). Nodes the
 * body shares through DEF/USE stay shared within the copy; values from outside the PROTO (nodes
 * given as field values) are shared, not copied. An EXTERNPROTO instance is an empty Group.
 */
final class ProtoExpansion {

    private final Map<String, Object> actual;
    private final NodeBudget budget;
    private final SourcePos at;
    private final IdentityHashMap<VrmlNode, VrmlNode> done = new IdentityHashMap<>();

    private ProtoExpansion(Map<String, Object> actual, NodeBudget budget, SourcePos at) {
        this.actual = actual;
        this.budget = budget;
        this.at = at;
    }

    /**
     * The node an instance of {@code proto} with the field values of {@code instance} stands for.
     * Every node copied is counted in {@code budget}; a copy nested deeper than the limit fails
     * (both at the instance, {@code at}).
     */
    static VrmlNode instantiate(Proto proto, VrmlNode instance, SourcePos at, NodeBudget budget)
            throws VrmlException {
        if (proto.external()) {
            budget.spend(at);
            return new VrmlNode(NodeTypes.builtIn("Group"), at);
        }
        Map<String, Object> actual = new HashMap<>(proto.defaults());
        actual.putAll(instance.fields());
        VrmlNode n = new ProtoExpansion(actual, budget, at).copy(proto.body().get(0));
        budget.checkHeight(n, at);
        return n;
    }

    /** A copy of a body node; recursion is as deep as the body, which the parser kept within the limit. */
    private VrmlNode copy(VrmlNode n) throws VrmlException {
        VrmlNode c = done.get(n);
        if (c != null) {
            return c;
        }
        budget.spend(at);
        c = new VrmlNode(n.type(), n.pos());
        done.put(n, c);
        for (Map.Entry<String, Object> e : n.fields().entrySet()) {
            c.set(e.getKey(), copyValue(e.getValue()));
        }
        c.seal();
        budget.checkHeight(c, at);
        return c;
    }

    private Object copyValue(Object v) throws VrmlException {
        if (v instanceof IsRef ref) {
            // Values from outside the PROTO (including nodes) are shared, not copied.
            return actual.get(ref.name());
        }
        if (v instanceof VrmlNode n) {
            return copy(n);
        }
        if (v instanceof List<?> l && !l.isEmpty() && l.get(0) instanceof VrmlNode) {
            List<VrmlNode> out = new ArrayList<>(l.size());
            for (Object o : l) {
                out.add(copy((VrmlNode) o));
            }
            return List.copyOf(out);
        }
        return v;
    }
}
