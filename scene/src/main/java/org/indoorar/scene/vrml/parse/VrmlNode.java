package org.indoorar.scene.vrml.parse;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.scene.vrml.SourcePos;

/**
 * One node of a parsed VRML scene: its type, the fields given in the file (values as listed in
 * {@link FieldType}), its DEF name and where it starts. A node that is {@code USE}d appears as the
 * same instance at every use (shared, not copied). PROTO instances are expanded: the node is the
 * first node of the PROTO body with the instance's values substituted, and carries the instance's
 * DEF name.
 *
 * <p>Nodes are built by {@link VrmlParser} and not modified afterwards: safe to read from any thread
 * once parsing returned. The field arrays are shared: do not modify them.
 */
public final class VrmlNode {

    private final NodeType type;
    private final SourcePos pos;
    private String defName;
    private final Map<String, Object> fields = new LinkedHashMap<>();
    private int height = 1;

    VrmlNode(NodeType type, SourcePos pos) {
        this.type = type;
        this.pos = pos;
    }

    /** The (built-in) node type name, e.g. {@code Transform}. */
    public String typeName() {
        return type.name();
    }

    /** The node's interface. */
    public NodeType type() {
        return type;
    }

    /** Where the node starts in its file. */
    public SourcePos pos() {
        return pos;
    }

    /** The DEF name, or null. */
    public String defName() {
        return defName;
    }

    void defName(String value) {
        this.defName = value;
    }

    void set(String field, Object value) {
        fields.put(field, value);
    }

    /** Nodes on the longest path down from this one, this one included (1 for a node without node fields). */
    int height() {
        return height;
    }

    /** Computes {@link #height()} from the node fields, once they are all set (their nodes are complete). */
    void seal() {
        int h = 0;
        for (Object v : fields.values()) {
            if (v instanceof VrmlNode n) {
                h = Math.max(h, n.height);
            } else if (v instanceof List<?> l && !l.isEmpty() && l.get(0) instanceof VrmlNode) {
                for (Object o : l) {
                    h = Math.max(h, ((VrmlNode) o).height);
                }
            }
        }
        height = h + 1;
    }

    /** The fields given in the file (absent fields take their VRML default). */
    public Map<String, Object> fields() {
        return Collections.unmodifiableMap(fields);
    }

    /** True when the field was given. */
    public boolean has(String field) {
        return fields.containsKey(field);
    }

    /** The raw value, or null when not given. */
    public Object get(String field) {
        return fields.get(field);
    }

    public boolean bool(String field, boolean dflt) {
        return fields.get(field) instanceof Boolean b ? b : dflt;
    }

    public int int32(String field, int dflt) {
        return fields.get(field) instanceof Integer i ? i : dflt;
    }

    public double number(String field, double dflt) {
        return fields.get(field) instanceof Double d ? d : dflt;
    }

    /** An SF vector (SFVec2f/3f, SFColor, SFRotation) or the default. */
    public double[] vec(String field, double... dflt) {
        return fields.get(field) instanceof double[] d ? d : dflt;
    }

    /** An MF numeric field (flat) or an empty array. */
    public double[] doubles(String field) {
        return fields.get(field) instanceof double[] d ? d : new double[0];
    }

    /** An MFInt32 field or an empty array. */
    public int[] ints(String field) {
        return fields.get(field) instanceof int[] d ? d : new int[0];
    }

    public String string(String field, String dflt) {
        return fields.get(field) instanceof String s ? s : dflt;
    }

    /** An MFString field (an SFString value counts as one element) or an empty list. */
    @SuppressWarnings("unchecked")
    public List<String> strings(String field) {
        Object v = fields.get(field);
        if (v instanceof List<?> l) {
            return (List<String>) l;
        }
        return v instanceof String s ? List.of(s) : List.of();
    }

    /** An SFNode field, or null. */
    public VrmlNode node(String field) {
        return fields.get(field) instanceof VrmlNode n ? n : null;
    }

    /** An MFNode field (an SFNode value counts as one element) or an empty list. */
    @SuppressWarnings("unchecked")
    public List<VrmlNode> nodes(String field) {
        Object v = fields.get(field);
        if (v instanceof List<?> l) {
            return (List<VrmlNode>) l;
        }
        return v instanceof VrmlNode n ? List.of(n) : List.of();
    }

    @Override
    public String toString() {
        return (defName != null ? "DEF " + defName + " " : "") + type.name() + " @" + pos;
    }
}
