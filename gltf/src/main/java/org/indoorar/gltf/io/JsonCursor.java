package org.indoorar.gltf.io;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.model.JsonPosition;

/**
 * Typed reads on Jackson's streaming parser for the glTF reader: each method reads the value at
 * the current token (and leaves the parser on its last token) or throws a {@link GltfException}
 * naming the line, the column and the JSON path of the value, e.g. {@code nodes[3].mesh}.
 */
final class JsonCursor {

    /** Reads the value of one object member; the parser is on the value's first token. */
    @FunctionalInterface
    interface Member {
        void read(String name) throws IOException;
    }

    /** Reads one array element; the parser is on the element's first token. */
    @FunctionalInterface
    interface Element<T> {
        T read() throws IOException;
    }

    private final Path file;
    private final JsonParser p;

    JsonCursor(Path file, JsonParser p) {
        this.file = file;
        this.p = p;
    }

    JsonParser parser() {
        return p;
    }

    /** Where the current token starts. */
    JsonPosition position() {
        JsonLocation l = p.currentTokenLocation();
        return new JsonPosition(l.getLineNr(), l.getColumnNr());
    }

    /** An error at the current token, prefixed with its JSON path. */
    GltfException error(String what) {
        JsonLocation l = p.currentTokenLocation();
        String path = path();
        return GltfException.inJson(file, l.getLineNr(), l.getColumnNr(), (path.isEmpty() ? "" : path + ": ") + what);
    }

    /**
     * An error about the object that started at {@code at}, called on its closing brace (the path is
     * then the object's own).
     */
    GltfException error(JsonPosition at, String what) {
        String path = path();
        return GltfException.inJson(file, at.line(), at.column(), (path.isEmpty() ? "" : path + ": ") + what);
    }

    /** The JSON path of the current value: {@code nodes[3].mesh}, empty for the root. */
    String path() {
        JsonToken t = p.currentToken();
        JsonStreamContext c = p.getParsingContext();
        if ((t == JsonToken.START_OBJECT || t == JsonToken.START_ARRAY) && c.getParent() != null) {
            c = c.getParent();
        }
        List<String> parts = new ArrayList<>();
        for (; c != null && !c.inRoot(); c = c.getParent()) {
            if (c.inArray()) {
                parts.add("[" + Math.max(0, c.getCurrentIndex()) + "]");
            } else if (c.getCurrentName() != null) {
                parts.add("." + c.getCurrentName());
            }
        }
        StringBuilder sb = new StringBuilder();
        for (int i = parts.size() - 1; i >= 0; i--) {
            sb.append(parts.get(i));
        }
        return sb.length() > 0 && sb.charAt(0) == '.' ? sb.substring(1) : sb.toString();
    }

    private String got() throws IOException {
        JsonToken t = p.currentToken();
        if (t == null) {
            return "the end of the JSON";
        }
        return switch (t) {
            case START_OBJECT -> "an object";
            case START_ARRAY -> "an array";
            case VALUE_STRING -> "the string \"" + abbreviate(p.getText()) + "\"";
            case VALUE_NUMBER_INT, VALUE_NUMBER_FLOAT -> "the number " + abbreviate(p.getText());
            case VALUE_TRUE -> "true";
            case VALUE_FALSE -> "false";
            case VALUE_NULL -> "null";
            default -> t.asString() == null ? t.name() : t.asString();
        };
    }

    private static String abbreviate(String s) {
        return s.length() > 40 ? s.substring(0, 40) + "..." : s;
    }

    private GltfException expected(String what) throws IOException {
        return error("expected " + what + ", got " + got());
    }

    /** Reads an object, calling {@code member} for each member (which must read or {@link #skip} the value). */
    void object(Member member) throws IOException {
        if (p.currentToken() != JsonToken.START_OBJECT) {
            throw expected("an object");
        }
        while (p.nextToken() == JsonToken.FIELD_NAME) {
            String name = p.currentName();
            p.nextToken();
            member.read(name);
        }
    }

    /** Reads an array, each element with {@code element}. */
    <T> List<T> array(Element<T> element) throws IOException {
        if (p.currentToken() != JsonToken.START_ARRAY) {
            throw expected("an array");
        }
        List<T> out = new ArrayList<>();
        while (p.nextToken() != JsonToken.END_ARRAY) {
            out.add(element.read());
        }
        return out;
    }

    /** Skips the current value (with everything inside it). */
    void skip() throws IOException {
        p.skipChildren();
    }

    /** Counts the elements of an array without reading them. */
    int count() throws IOException {
        if (p.currentToken() != JsonToken.START_ARRAY) {
            throw expected("an array");
        }
        int n = 0;
        while (p.nextToken() != JsonToken.END_ARRAY) {
            p.skipChildren();
            n++;
        }
        return n;
    }

    String string() throws IOException {
        if (p.currentToken() != JsonToken.VALUE_STRING) {
            throw expected("a string");
        }
        return p.getText();
    }

    boolean bool() throws IOException {
        JsonToken t = p.currentToken();
        if (t != JsonToken.VALUE_TRUE && t != JsonToken.VALUE_FALSE) {
            throw expected("true or false");
        }
        return t == JsonToken.VALUE_TRUE;
    }

    /** A finite number. */
    double number() throws IOException {
        JsonToken t = p.currentToken();
        if (t != JsonToken.VALUE_NUMBER_INT && t != JsonToken.VALUE_NUMBER_FLOAT) {
            throw expected("a number");
        }
        double d = p.getDoubleValue();
        if (!Double.isFinite(d)) {
            throw error("the number " + abbreviate(p.getText()) + " is out of range");
        }
        return d;
    }

    /** A whole number in [min, max] (written as an integer, or as a number with no fraction). */
    long whole(long min, long max, String what) throws IOException {
        JsonToken t = p.currentToken();
        double d;
        if (t == JsonToken.VALUE_NUMBER_INT && p.getNumberType() != JsonParser.NumberType.BIG_INTEGER) {
            d = p.getLongValue();
        } else if (t == JsonToken.VALUE_NUMBER_INT || t == JsonToken.VALUE_NUMBER_FLOAT) {
            d = p.getDoubleValue();
        } else {
            throw expected(what);
        }
        if (d != Math.rint(d) || d < min || d > max) {
            throw error("expected " + what + ", got " + got());
        }
        return (long) d;
    }

    /** An index into a glTF array: a whole number from 0. */
    int index() throws IOException {
        return (int) whole(0, Integer.MAX_VALUE, "an index (a whole number from 0)");
    }

    /** A count or a length: a whole number from 0. */
    long length() throws IOException {
        return whole(0, Long.MAX_VALUE / 4, "a length (a whole number from 0)");
    }

    /** A glTF enum: a whole number. */
    int code() throws IOException {
        return (int) whole(Integer.MIN_VALUE, Integer.MAX_VALUE, "a whole number");
    }

    /** An array of indices. */
    List<Integer> indices() throws IOException {
        return array(this::index);
    }

    /** An array of strings. */
    List<String> strings() throws IOException {
        return array(this::string);
    }

    /** An array of exactly {@code n} numbers, or of any length when {@code n} is negative. */
    double[] numbers(int n) throws IOException {
        List<Double> l = array(this::number);
        if (n >= 0 && l.size() != n) {
            throw error("expected " + n + " numbers, got " + l.size());
        }
        double[] out = new double[l.size()];
        for (int i = 0; i < out.length; i++) {
            out[i] = l.get(i);
        }
        return out;
    }

    /** An object of free-form values (extras). */
    Map<String, Object> freeObject() throws IOException {
        if (p.currentToken() != JsonToken.START_OBJECT) {
            throw expected("an object");
        }
        @SuppressWarnings("unchecked")
        Map<String, Object> m = (Map<String, Object>) value();
        return m;
    }

    /**
     * Any JSON value: Map (in key order), List, String, Double, Boolean or null. Recursive, and so
     * bounded by the parser's nesting limit.
     */
    Object value() throws IOException {
        JsonToken t = p.currentToken();
        if (t == null) {
            throw expected("a value");
        }
        switch (t) {
            case START_OBJECT: {
                Map<String, Object> m = new LinkedHashMap<>();
                object(name -> m.put(name, value()));
                return m;
            }
            case START_ARRAY:
                return array(this::value);
            case VALUE_STRING:
                return p.getText();
            case VALUE_NUMBER_INT:
            case VALUE_NUMBER_FLOAT:
                return number();
            case VALUE_TRUE:
                return Boolean.TRUE;
            case VALUE_FALSE:
                return Boolean.FALSE;
            case VALUE_NULL:
                return null;
            default:
                throw expected("a value");
        }
    }
}
