package org.indoorar.gltf;

import java.util.List;
import java.util.Objects;

/**
 * A glTF mesh: one or more primitives drawn together.
 *
 * @param name       the name (may be null)
 * @param primitives at least one primitive
 */
public record Mesh(String name, List<Primitive> primitives) {

    public Mesh {
        Objects.requireNonNull(primitives, "primitives");
        if (primitives.isEmpty()) {
            throw new IllegalArgumentException("a mesh needs at least one primitive");
        }
        primitives = List.copyOf(primitives);
    }

    /** A mesh of one primitive. */
    public static Mesh of(String name, Primitive primitive) {
        return new Mesh(name, List.of(primitive));
    }

    /** Triangles in all TRIANGLES primitives. */
    public long triangleCount() {
        return primitives.stream().filter(p -> p.mode() == PrimitiveMode.TRIANGLES)
                .mapToLong(Primitive::elementCount).sum();
    }
}
