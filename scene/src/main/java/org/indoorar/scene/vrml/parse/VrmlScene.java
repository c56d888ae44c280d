package org.indoorar.scene.vrml.parse;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.indoorar.scene.vrml.SourcePos;
import org.indoorar.scene.vrml.VrmlWarning;

/**
 * A parsed VRML97 file.
 *
 * @param file     the file read (null for text)
 * @param roots    the top-level nodes, in file order (Inline nodes not yet resolved)
 * @param defs     every DEF name at file scope to its node (the last one when a name is reused)
 * @param routes   the ROUTE statements (kept, not executed)
 * @param warnings what was read but will not be converted
 */
public record VrmlScene(Path file, List<VrmlNode> roots, Map<String, VrmlNode> defs, List<Route> routes,
                        List<VrmlWarning> warnings) {

    /**
     * A ROUTE statement.
     *
     * @param fromNode  DEF name of the source node
     * @param fromEvent its eventOut
     * @param toNode    DEF name of the target node
     * @param toEvent   its eventIn
     * @param pos       where it is
     */
    public record Route(String fromNode, String fromEvent, String toNode, String toEvent, SourcePos pos) {
    }
}
