package org.indoorar.scene.vrml.parse;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.indoorar.scene.vrml.SourcePos;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlWarning;
import org.indoorar.scene.vrml.parse.Lexer.Kind;

/**
 * A VRML97 (ISO/IEC 14772-1, UTF-8 classic encoding) parser: header check, comments, every field
 * type, DEF/USE (the used node is shared), PROTO declarations and instances (expanded in place,
 * nested PROTOs scoped to their body), EXTERNPROTO (declared; instances are kept as empty groups
 * with a warning), Script (fields parsed, not run: a warning), ROUTE (kept, not executed: noted).
 *
 * <p>Errors are {@link VrmlException}s naming file, line and column; parsing never loops: every
 * step consumes a token or fails.
 *
 * <p>One parser per file and thread: the parse state lives in the instance.
 */
public final class VrmlParser {

    private static final Pattern HEADER = Pattern.compile("#VRML[ \\t]+V2\\.0[ \\t]+utf8(?:[ \\t].*)?");
    private static final Pattern X3D_HEADER = Pattern.compile("#(?:X3D|VRML)[ \\t]+V?(\\d+\\.\\d+).*");

    /** One name scope: a file or a PROTO body. */
    private static final class Scope {
        final Map<String, Proto> protos = new HashMap<>();
        final Map<String, VrmlNode> defs = new LinkedHashMap<>();
        final Proto proto; // the PROTO whose body this is, or null for a file

        Scope(Proto proto) {
            this.proto = proto;
        }
    }

    private final Lexer lex;
    private final FieldValues values;
    private final Path file;
    private final Deque<Scope> scopes = new ArrayDeque<>();
    private final List<VrmlWarning> warnings = new ArrayList<>();
    private final List<VrmlScene.Route> routes = new ArrayList<>();
    private final NodeBudget budget;
    private int scriptCount;
    /** Node bodies and PROTO bodies open around the token being read: the parser's recursion. */
    private int depth;

    private VrmlParser(String text, Path file, int offset, int line, NodeBudget budget) {
        this.lex = new Lexer(text, file, offset, line);
        this.file = file;
        this.budget = budget;
        this.values = new FieldValues(lex, this, budget.limits());
    }

    /** Reads and parses a file, within {@link org.indoorar.scene.vrml.VrmlLimits#DEFAULT}. */
    public static VrmlScene parse(Path file) throws IOException, VrmlException {
        return parse(file, NodeBudget.defaults());
    }

    /** Reads and parses a file, counting its nodes in {@code budget} (shared by the files of one conversion). */
    public static VrmlScene parse(Path file, NodeBudget budget) throws IOException, VrmlException {
        return parse(SourceText.read(file, budget.limits().maxFileBytes()), file, budget);
    }

    /** Parses VRML text; {@code file} is used in messages and may be null. */
    public static VrmlScene parse(String text, Path file) throws VrmlException {
        return parse(text, file, NodeBudget.defaults());
    }

    /** Parses VRML text, counting its nodes in {@code budget}; {@code file} is used in messages and may be null. */
    public static VrmlScene parse(String text, Path file, NodeBudget budget) throws VrmlException {
        int start = text.startsWith("\uFEFF") ? 1 : 0;
        int eol = text.indexOf('\n', start);
        String header = (eol < 0 ? text.substring(start) : text.substring(start, eol)).replace("\r", "");
        if (!HEADER.matcher(header).matches()) {
            Matcher m = X3D_HEADER.matcher(header);
            String why = m.matches() && !m.group(1).equals("2.0")
                    ? "version " + m.group(1) + " is not supported (only VRML97, '#VRML V2.0 utf8')"
                    : "the first line must be the VRML97 header '#VRML V2.0 utf8', found '"
                    + (header.length() > 60 ? header.substring(0, 60) + "..." : header) + "'";
            throw new VrmlException(file, 1, 1, why);
        }
        VrmlParser p = new VrmlParser(text, file, eol < 0 ? text.length() : eol + 1, 2, budget);
        return p.parseScene();
    }

    private VrmlScene parseScene() throws VrmlException {
        Scope scope = new Scope(null);
        scopes.push(scope);
        List<VrmlNode> roots = new ArrayList<>();
        while (lex.peek() != Kind.EOF) {
            if (lex.peekIs(Kind.RBRACE) || lex.peekIs(Kind.RBRACKET) || lex.peekIs(Kind.LBRACE)
                    || lex.peekIs(Kind.LBRACKET)) {
                throw lex.errorHere("unexpected " + lex.tokenText() + " at the top level");
            }
            if (lex.peekIs(Kind.STRING)) {
                throw lex.errorHere("unexpected string " + lex.tokenText() + " at the top level");
            }
            VrmlNode n = statement(true);
            if (n != null) {
                roots.add(n);
            }
        }
        if (!routes.isEmpty()) {
            warnings.add(new VrmlWarning(routes.get(0).pos(), routes.size()
                    + " ROUTE statement(s) kept but not executed (animation and interaction are not converted)"));
        }
        return new VrmlScene(file, List.copyOf(roots), Collections.unmodifiableMap(scope.defs),
                List.copyOf(routes), List.copyOf(warnings));
    }

    /**
     * A statement: PROTO, EXTERNPROTO, ROUTE or a node. Returns the node, or null for the others.
     */
    private VrmlNode statement(boolean topLevel) throws VrmlException {
        if (lex.peekWord("PROTO")) {
            proto();
            return null;
        }
        if (lex.peekWord("EXTERNPROTO")) {
            externProto();
            return null;
        }
        if (lex.peekWord("ROUTE")) {
            route();
            return null;
        }
        for (String x3d : new String[] {"IMPORT", "EXPORT", "PROFILE", "COMPONENT", "META", "UNIT"}) {
            if (lex.peekWord(x3d)) {
                throw lex.errorHere(x3d + " is an X3D statement, not allowed in VRML97");
            }
        }
        return nodeStatement();
    }

    /** {@code [DEF name] Type { body } | USE name}. */
    VrmlNode nodeStatement() throws VrmlException {
        if (lex.peekWord("USE")) {
            lex.word("USE");
            SourcePos at = lex.tokenPos();
            String name = lex.word("a DEF name after USE");
            VrmlNode n = scopes.peek().defs.get(name);
            if (n == null) {
                throw new VrmlException(file, at.line(), at.column(), "USE " + name + ": no node DEF " + name
                        + " before this point" + (scopes.peek().proto != null ? " in this PROTO body" : ""));
            }
            return n;
        }
        String def = null;
        if (lex.peekWord("DEF")) {
            lex.word("DEF");
            SourcePos at = lex.tokenPos();
            def = lex.word("a name after DEF");
            checkId(def, at);
            if (scopes.peek().defs.containsKey(def)) {
                warnings.add(new VrmlWarning(at, "DEF " + def + " defined again; later USEs refer to this one"));
            }
        }
        if (lex.peek() != Kind.WORD) {
            throw lex.errorHere("expected a node type but found " + lex.tokenText());
        }
        SourcePos at = lex.tokenPos();
        String typeName = lex.word("a node type");
        VrmlNode n = node(typeName, at);
        if (def != null) {
            if (n != null) {
                n.defName(def);
                scopes.peek().defs.put(def, n);
            }
        }
        return n;
    }

    private void checkId(String id, SourcePos at) throws VrmlException {
        char c = id.charAt(0);
        if ((c >= '0' && c <= '9') || c == '+' || c == '-' || id.indexOf('.') >= 0 || id.indexOf('\'') >= 0
                || id.indexOf('\\') >= 0) {
            throw new VrmlException(file, at.line(), at.column(), "'" + id + "' is not a valid VRML name");
        }
    }

    private Proto findProto(String name) {
        for (Scope s : scopes) {
            Proto p = s.protos.get(name);
            if (p != null) {
                return p;
            }
        }
        return null;
    }

    private VrmlNode node(String typeName, SourcePos at) throws VrmlException {
        if (depth >= budget.limits().maxNesting()) {
            throw budget.nestedTooDeep(at);
        }
        depth++;
        try {
            return nodeBody(typeName, at);
        } finally {
            depth--;
        }
    }

    private VrmlNode nodeBody(String typeName, SourcePos at) throws VrmlException {
        Proto proto = findProto(typeName);
        NodeType type = proto != null ? proto.iface() : NodeTypes.builtIn(typeName);
        if (type == null) {
            throw new VrmlException(file, at.line(), at.column(), "unknown node type '" + typeName + "'");
        }
        boolean script = proto == null && typeName.equals("Script");
        Map<String, FieldType> scriptFields = script ? new LinkedHashMap<>() : null;
        budget.spend(at);
        VrmlNode n = new VrmlNode(type, at);
        lex.expect(Kind.LBRACE, "'{' after " + typeName);
        while (!lex.peekIs(Kind.RBRACE)) {
            if (lex.peek() == Kind.EOF) {
                throw lex.errorHere("end of file inside " + typeName + " (started at line " + at.line()
                        + ", column " + at.column() + "): missing '}'");
            }
            if (lex.peek() != Kind.WORD) {
                throw lex.errorHere("expected a field name of " + typeName + " but found " + lex.tokenText());
            }
            if (lex.peekWord("ROUTE")) {
                route();
                continue;
            }
            if (lex.peekWord("PROTO")) {
                proto();
                continue;
            }
            if (lex.peekWord("EXTERNPROTO")) {
                externProto();
                continue;
            }
            SourcePos fpos = lex.tokenPos();
            String fname = lex.word("a field name");
            if (script && (fname.equals("field") || fname.equals("eventIn") || fname.equals("eventOut")
                    || fname.equals("exposedField"))) {
                scriptInterface(n, fname, scriptFields);
                continue;
            }
            FieldType ft = type.fields().get(fname);
            if (ft == null && scriptFields != null) {
                ft = scriptFields.get(fname);
            }
            if (ft == null) {
                if (isEvent(type, fname)) {
                    if (lex.peekWord("IS")) {
                        lex.word("IS");
                        isTarget(fpos, fname);
                        continue;
                    }
                    throw new VrmlException(file, fpos.line(), fpos.column(), "'" + fname + "' is an event of "
                            + typeName + ", not a field: it cannot be given a value");
                }
                throw new VrmlException(file, fpos.line(), fpos.column(), typeName + " has no field '" + fname + "'");
            }
            if (lex.peekWord("IS")) {
                lex.word("IS");
                n.set(fname, isTarget(fpos, fname));
                continue;
            }
            n.set(fname, values.value(ft, typeName + "." + fname));
        }
        lex.expect(Kind.RBRACE, "'}'");
        if (script) {
            scriptCount++;
            String url = n.strings("url").isEmpty() ? "no url" : n.strings("url").get(0);
            warnings.add(new VrmlWarning(at, "Script not run (" + (url.length() > 40 ? url.substring(0, 40) + "..."
                    : url) + "): scripted behaviour is not converted"));
        }
        n.seal();
        if (proto != null) {
            return ProtoExpansion.instantiate(proto, n, at, budget);
        }
        budget.checkHeight(n, at);
        return n;
    }

    private static boolean isEvent(NodeType type, String name) {
        if (type.events().containsKey(name)) {
            return true;
        }
        if (name.startsWith("set_") && type.fields().containsKey(name.substring(4))) {
            return true;
        }
        return name.endsWith("_changed") && type.fields().containsKey(name.substring(0, name.length() - 8));
    }

    /** The name after IS: must be in the PROTO interface being defined. */
    private IsRef isTarget(SourcePos fpos, String fname) throws VrmlException {
        SourcePos at = lex.tokenPos();
        String name = lex.word("an interface name after IS");
        Proto p = scopes.peek().proto;
        if (p == null) {
            throw new VrmlException(file, fpos.line(), fpos.column(), fname + " IS " + name
                    + ": IS is only allowed inside a PROTO body");
        }
        if (!p.iface().fields().containsKey(name) && !p.iface().events().containsKey(name)) {
            throw new VrmlException(file, at.line(), at.column(), "IS " + name + ": PROTO " + p.iface().name()
                    + " declares no field or event '" + name + "'");
        }
        return new IsRef(name, at);
    }

    private void scriptInterface(VrmlNode n, String kind, Map<String, FieldType> scriptFields) throws VrmlException {
        SourcePos tpos = lex.tokenPos();
        String tname = lex.word("a field type");
        FieldType ft = FieldType.parse(tname);
        if (ft == null) {
            throw new VrmlException(file, tpos.line(), tpos.column(), "unknown field type '" + tname + "'");
        }
        SourcePos npos = lex.tokenPos();
        String name = lex.word("a field name");
        checkId(name, npos);
        if (kind.equals("field") || kind.equals("exposedField")) {
            scriptFields.put(name, ft);
            if (lex.peekWord("IS")) {
                lex.word("IS");
                n.set(name, isTarget(npos, name));
            } else {
                n.set(name, values.value(ft, "Script field " + name));
            }
        } else if (lex.peekWord("IS")) {
            lex.word("IS");
            isTarget(npos, name);
        }
    }

    void route() throws VrmlException {
        SourcePos at = lex.tokenPos();
        lex.word("ROUTE");
        String from = lex.word("NodeName.eventOut after ROUTE");
        if (!lex.peekWord("TO")) {
            throw lex.errorHere("expected TO in ROUTE but found " + lex.tokenText());
        }
        lex.word("TO");
        String to = lex.word("NodeName.eventIn after TO");
        int a = from.indexOf('.');
        int b = to.indexOf('.');
        if (a <= 0 || b <= 0 || a == from.length() - 1 || b == to.length() - 1) {
            throw new VrmlException(file, at.line(), at.column(), "ROUTE needs NodeName.event TO NodeName.event, got '"
                    + from + " TO " + to + "'");
        }
        routes.add(new VrmlScene.Route(from.substring(0, a), from.substring(a + 1), to.substring(0, b),
                to.substring(b + 1), at));
    }

    /** {@code PROTO name [ interface ] { body }}. */
    private void proto() throws VrmlException {
        SourcePos at = lex.tokenPos();
        if (depth >= budget.limits().maxNesting()) {
            throw budget.nestedTooDeep(at);
        }
        depth++;
        try {
            protoDeclaration(at);
        } finally {
            depth--;
        }
    }

    private void protoDeclaration(SourcePos at) throws VrmlException {
        lex.word("PROTO");
        SourcePos npos = lex.tokenPos();
        String name = lex.word("a PROTO name");
        checkId(name, npos);
        Map<String, FieldType> fields = new LinkedHashMap<>();
        Map<String, FieldType> events = new LinkedHashMap<>();
        Map<String, Object> defaults = new LinkedHashMap<>();
        lex.expect(Kind.LBRACKET, "'[' to open the interface of PROTO " + name);
        while (!lex.peekIs(Kind.RBRACKET)) {
            interfaceDecl(name, fields, events, defaults, true);
        }
        lex.expect(Kind.RBRACKET, "']'");
        List<VrmlNode> body = new ArrayList<>();
        Proto proto = new Proto(new NodeType(name, fields, events), defaults, body, false, List.of(), at);
        lex.expect(Kind.LBRACE, "'{' to open the body of PROTO " + name);
        scopes.push(new Scope(proto));
        // The PROTO is visible in its own body's nested declarations only after it is complete,
        // so recursion is impossible.
        try {
            while (!lex.peekIs(Kind.RBRACE)) {
                if (lex.peek() == Kind.EOF) {
                    throw lex.errorHere("end of file inside the body of PROTO " + name + " (line " + at.line()
                            + "): missing '}'");
                }
                VrmlNode n = statement(false);
                if (n != null) {
                    body.add(n);
                }
            }
        } finally {
            scopes.pop();
        }
        lex.expect(Kind.RBRACE, "'}'");
        if (body.isEmpty()) {
            throw new VrmlException(file, at.line(), at.column(), "PROTO " + name + " has an empty body (VRML97 needs "
                    + "at least one node)");
        }
        scopes.peek().protos.put(name, proto);
    }

    private void interfaceDecl(String owner, Map<String, FieldType> fields, Map<String, FieldType> events,
                               Map<String, Object> defaults, boolean withValues) throws VrmlException {
        if (lex.peek() == Kind.EOF) {
            throw lex.errorHere("end of file in the interface of " + owner + ": missing ']'");
        }
        SourcePos kpos = lex.tokenPos();
        String kind = lex.word("field, exposedField, eventIn or eventOut");
        if (!kind.equals("field") && !kind.equals("exposedField") && !kind.equals("eventIn")
                && !kind.equals("eventOut")) {
            throw new VrmlException(file, kpos.line(), kpos.column(), "expected field, exposedField, eventIn or "
                    + "eventOut in the interface of " + owner + " but found '" + kind + "'");
        }
        SourcePos tpos = lex.tokenPos();
        String tname = lex.word("a field type");
        FieldType ft = FieldType.parse(tname);
        if (ft == null) {
            throw new VrmlException(file, tpos.line(), tpos.column(), "unknown field type '" + tname + "'");
        }
        SourcePos npos = lex.tokenPos();
        String name = lex.word("a field name");
        checkId(name, npos);
        if (kind.equals("eventIn") || kind.equals("eventOut")) {
            events.put(name, ft);
        } else {
            fields.put(name, ft);
            if (withValues) {
                defaults.put(name, values.value(ft, owner + "." + name));
            }
        }
    }

    /** {@code EXTERNPROTO name [ interface without values ] urls}. */
    private void externProto() throws VrmlException {
        SourcePos at = lex.tokenPos();
        lex.word("EXTERNPROTO");
        SourcePos npos = lex.tokenPos();
        String name = lex.word("an EXTERNPROTO name");
        checkId(name, npos);
        Map<String, FieldType> fields = new LinkedHashMap<>();
        Map<String, FieldType> events = new LinkedHashMap<>();
        lex.expect(Kind.LBRACKET, "'[' to open the interface of EXTERNPROTO " + name);
        while (!lex.peekIs(Kind.RBRACKET)) {
            interfaceDecl(name, fields, events, null, false);
        }
        lex.expect(Kind.RBRACKET, "']'");
        @SuppressWarnings("unchecked")
        List<String> urls = (List<String>) values.value(FieldType.MFString, "EXTERNPROTO " + name + " url");
        scopes.peek().protos.put(name, new Proto(new NodeType(name, fields, events), Map.of(), List.of(), true,
                urls, at));
        warnings.add(new VrmlWarning(at, "EXTERNPROTO " + name + " is not loaded (" + (urls.isEmpty() ? "no url"
                : urls.get(0)) + "): its instances are converted as empty groups"));
    }
}
