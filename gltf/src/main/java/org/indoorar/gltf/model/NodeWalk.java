package org.indoorar.gltf.model;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.List;

/**
 * Walks a node hierarchy depth first, parents before children and children in file order, with
 * an explicit stack: however deep a file nests its nodes, the walk uses no more Java stack than a
 * flat one. (A checked {@link Gltf} nests at most {@link org.indoorar.gltf.GltfLimits#MAX_NODE_DEPTH}.)
 */
public final class NodeWalk {

    /** What a walk calls for every node. */
    @FunctionalInterface
    public interface Visitor<T> {
        /**
         * Visits a node and returns what its children receive as their {@code parent} (a transform,
         * an engine node).
         *
         * @param index  the node's index
         * @param node   the node
         * @param parent what the node's parent returned (the walk's root value for a root node)
         * @param depth  1 for a root node, 2 for its children, ...
         */
        T visit(int index, GltfNode node, T parent, int depth);
    }

    private NodeWalk() {
    }

    /**
     * Visits every node under {@code roots}, each once.
     *
     * @throws IllegalStateException when a node is reached twice (the document was not checked)
     */
    public static <T> void depthFirst(Gltf gltf, List<Integer> roots, T rootValue, Visitor<T> visitor) {
        List<GltfNode> nodes = gltf.nodes();
        boolean[] seen = new boolean[nodes.size()];
        record Item<T>(int index, T parent, int depth) {
        }
        Deque<Item<T>> todo = new ArrayDeque<>();
        for (int i = roots.size() - 1; i >= 0; i--) {
            todo.push(new Item<>(roots.get(i), rootValue, 1));
        }
        while (!todo.isEmpty()) {
            Item<T> item = todo.pop();
            if (seen[item.index()]) {
                throw new IllegalStateException("nodes[" + item.index() + "] is reached twice");
            }
            seen[item.index()] = true;
            GltfNode n = nodes.get(item.index());
            T value = visitor.visit(item.index(), n, item.parent(), item.depth());
            List<Integer> kids = n.children();
            for (int i = kids.size() - 1; i >= 0; i--) {
                todo.push(new Item<>(kids.get(i), value, item.depth() + 1));
            }
        }
    }
}
