package org.indoorar.scene.vrml.parse;

import java.util.List;
import java.util.Map;
import org.indoorar.scene.vrml.SourcePos;

/**
 * A PROTO or EXTERNPROTO declaration.
 *
 * @param iface    the new node type: the declared fields and events
 * @param defaults the fields' default values (PROTO only)
 * @param body     the body's nodes; the first is what an instance becomes (empty for EXTERNPROTO)
 * @param external true for an EXTERNPROTO (not loaded)
 * @param urls     an EXTERNPROTO's urls
 * @param pos      where it is declared
 */
record Proto(NodeType iface, Map<String, Object> defaults, List<VrmlNode> body, boolean external,
             List<String> urls, SourcePos pos) {
}
