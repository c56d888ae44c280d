package org.indoorar.gltf.model;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Helpers for the free-form JSON values of {@code extras}: a JSON object is a {@code Map<String,
 * Object>} in key order, an array a {@code List}, a number a {@code Double} (as read; the writer
 * also takes other {@link Number}s and primitive arrays), plus {@code String}, {@code Boolean}
 * and null.
 */
public final class JsonValues {

    private JsonValues() {
    }

    /** An unmodifiable copy in the same key order (empty for null). */
    static Map<String, Object> frozen(Map<String, Object> m) {
        return m == null || m.isEmpty() ? Map.of() : Collections.unmodifiableMap(new LinkedHashMap<>(m));
    }

    /** {@code m.get(key)} when it is a JSON object, else null. */
    @SuppressWarnings("unchecked")
    public static Map<String, Object> object(Map<String, Object> m, String key) {
        return m != null && m.get(key) instanceof Map<?, ?> o ? (Map<String, Object>) o : null;
    }

    /** {@code m.get(key)} when it is a JSON array, else null. */
    public static List<?> array(Map<String, Object> m, String key) {
        return m != null && m.get(key) instanceof List<?> l ? l : null;
    }
}
