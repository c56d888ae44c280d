package org.indoorar.gltf;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * A glTF node: a named transform in the site-local frame with optional mesh, light, camera,
 * children and extras. The transform is applied as T * R * S (translation in metres, rotation a
 * unit quaternion x, y, z, w, scale per axis). Several nodes may use the same mesh (each draws it
 * through its own transform); a node has at most one parent.
 *
 * @param name        the name (the element id in IndoorAR; may be null)
 * @param children    indices of child nodes (as returned by {@link GltfBuilder#addNode})
 * @param translation x, y, z in metres (3 values) or null for none
 * @param rotation    unit quaternion x, y, z, w (4 values) or null for identity
 * @param scale       x, y, z (3 values) or null for 1
 * @param mesh        mesh index or -1
 * @param light       light index (KHR_lights_punctual) or -1
 * @param camera      camera index (as returned by {@link GltfBuilder#addCamera}) or -1
 * @param extras      application data written as the node's {@code extras} (String, Number, Boolean,
 *                    List, Map values); empty for none
 */
public record Node(String name, List<Integer> children, double[] translation, double[] rotation,
                   double[] scale, int mesh, int light, int camera, Map<String, Object> extras) {

    public Node {
        children = children == null ? List.of() : List.copyOf(children);
        extras = extras == null ? Map.of() : java.util.Collections.unmodifiableMap(new LinkedHashMap<>(extras));
        check("translation", translation, 3);
        check("rotation", rotation, 4);
        check("scale", scale, 3);
        translation = translation == null ? null : translation.clone();
        rotation = rotation == null ? null : rotation.clone();
        scale = scale == null ? null : scale.clone();
    }

    /** A node without a camera. */
    public Node(String name, List<Integer> children, double[] translation, double[] rotation, double[] scale,
                int mesh, int light, Map<String, Object> extras) {
        this(name, children, translation, rotation, scale, mesh, light, -1, extras);
    }

    private static void check(String what, double[] a, int n) {
        if (a == null) {
            return;
        }
        if (a.length != n) {
            throw new IllegalArgumentException(what + " needs " + n + " values, got " + a.length);
        }
        for (double d : a) {
            if (!Double.isFinite(d)) {
                throw new IllegalArgumentException(what + ": non-finite value " + d);
            }
        }
    }

    /** A node with a mesh and no transform. */
    public static Node ofMesh(String name, int mesh) {
        return new Node(name, List.of(), null, null, null, mesh, -1, -1, Map.of());
    }

    /** A group node with children and no transform. */
    public static Node group(String name, List<Integer> children) {
        return new Node(name, children, null, null, null, -1, -1, -1, Map.of());
    }

    /** A copy with another translation (metres, site-local). */
    public Node withTranslation(double x, double y, double z) {
        return new Node(name, children, new double[] {x, y, z}, rotation, scale, mesh, light, camera, extras);
    }

    /** A copy with another rotation (unit quaternion x, y, z, w). */
    public Node withRotation(double x, double y, double z, double w) {
        return new Node(name, children, translation, new double[] {x, y, z, w}, scale, mesh, light, camera, extras);
    }

    /** A copy with another scale. */
    public Node withScale(double x, double y, double z) {
        return new Node(name, children, translation, rotation, new double[] {x, y, z}, mesh, light, camera, extras);
    }

    /** A copy with these children. */
    public Node withChildren(List<Integer> value) {
        return new Node(name, value, translation, rotation, scale, mesh, light, camera, extras);
    }

    /** A copy with a light. */
    public Node withLight(int value) {
        return new Node(name, children, translation, rotation, scale, mesh, value, camera, extras);
    }

    /** A copy with a camera (its index in {@link GltfBuilder#addCamera}'s order). */
    public Node withCamera(int value) {
        return new Node(name, children, translation, rotation, scale, mesh, light, value, extras);
    }

    /** A copy with another mesh (-1 for none). */
    public Node withMesh(int value) {
        return new Node(name, children, translation, rotation, scale, value, light, camera, extras);
    }

    /** A copy with one more extras entry. */
    public Node withExtra(String key, Object value) {
        Map<String, Object> m = new LinkedHashMap<>(extras);
        m.put(Objects.requireNonNull(key), value);
        return new Node(name, children, translation, rotation, scale, mesh, light, camera, m);
    }

    @Override
    public double[] translation() {
        return translation == null ? null : translation.clone();
    }

    @Override
    public double[] rotation() {
        return rotation == null ? null : rotation.clone();
    }

    @Override
    public double[] scale() {
        return scale == null ? null : scale.clone();
    }
}
