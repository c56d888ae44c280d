package org.indoorar.scene.vrml.parse;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The interface of a node type: its fields (with their types) and the names of its events.
 * Built-in VRML97 types come from {@link NodeTypes}; PROTO and EXTERNPROTO declarations make new
 * ones.
 *
 * @param name   the type name
 * @param fields field and exposedField names to types (values may be given in a node body)
 * @param events eventIn and eventOut names to types (no value may be given)
 */
public record NodeType(String name, Map<String, FieldType> fields, Map<String, FieldType> events) {

    public NodeType {
        fields = Collections.unmodifiableMap(new LinkedHashMap<>(fields));
        events = Collections.unmodifiableMap(new LinkedHashMap<>(events));
    }
}
