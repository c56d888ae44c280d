package org.indoorar.scene.vrml.parse;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.indoorar.scene.vrml.SourcePos;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlLimits;
import org.indoorar.scene.vrml.parse.Lexer.Kind;

/**
 * Reads field values of every VRML97 type from the token stream, as the Java values listed in
 * {@link FieldType}: numbers, vectors and their lists (a single value without brackets is a list
 * of one), strings, SFImage, and nodes (read by the parser: a node, USE or NULL).
 */
final class FieldValues {

    private final Lexer lex;
    private final VrmlParser parser;
    private final VrmlLimits limits;

    FieldValues(Lexer lex, VrmlParser parser, VrmlLimits limits) {
        this.lex = lex;
        this.parser = parser;
        this.limits = limits;
    }

    /** Reads one value of type {@code t}; {@code what} names the field in messages (e.g. {@code Box.size}). */
    Object value(FieldType t, String what) throws VrmlException {
        switch (t) {
            case SFBool:
                return bool(what);
            case SFInt32:
                return lex.integer(what);
            case SFFloat:
            case SFTime:
                return lex.number(what);
            case SFString:
                return lex.string(what);
            case SFVec2f:
            case SFVec3f:
            case SFColor:
            case SFRotation: {
                double[] v = new double[t.components()];
                for (int i = 0; i < v.length; i++) {
                    v[i] = lex.number(what + " (" + v.length + " numbers)");
                }
                return v;
            }
            case SFImage:
                return image(what);
            case SFNode:
                if (lex.peekWord("NULL")) {
                    lex.word("NULL");
                    return null;
                }
                return sfNode(what);
            case MFNode:
                return mfNode(what);
            case MFString: {
                List<String> out = new ArrayList<>();
                if (lex.peekIs(Kind.LBRACKET)) {
                    lex.expect(Kind.LBRACKET, "'['");
                    while (!lex.peekIs(Kind.RBRACKET)) {
                        out.add(lex.string(what));
                    }
                    lex.expect(Kind.RBRACKET, "']'");
                } else {
                    out.add(lex.string(what));
                }
                return List.copyOf(out);
            }
            case MFInt32: {
                if (!lex.peekIs(Kind.LBRACKET)) {
                    return new int[] {lex.integer(what)};
                }
                lex.expect(Kind.LBRACKET, "'['");
                int[] a = new int[16];
                int n = 0;
                while (!lex.peekIs(Kind.RBRACKET)) {
                    if (n == a.length) {
                        a = Arrays.copyOf(a, a.length * 2);
                    }
                    a[n++] = lex.integer(what);
                }
                lex.expect(Kind.RBRACKET, "']'");
                return Arrays.copyOf(a, n);
            }
            default: { // MFFloat, MFTime, MFVec2f, MFVec3f, MFColor, MFRotation
                int k = t.components();
                if (!lex.peekIs(Kind.LBRACKET)) {
                    double[] v = new double[k];
                    for (int i = 0; i < k; i++) {
                        v[i] = lex.number(what);
                    }
                    return v;
                }
                SourcePos open = lex.tokenPos();
                lex.expect(Kind.LBRACKET, "'['");
                double[] a = new double[48];
                int n = 0;
                while (!lex.peekIs(Kind.RBRACKET)) {
                    if (n == a.length) {
                        a = Arrays.copyOf(a, a.length * 2);
                    }
                    a[n++] = lex.number(what);
                }
                if (n % k != 0) {
                    throw lex.errorHere(what + ": " + n + " numbers in the list opened at line " + open.line()
                            + ", column " + open.column() + ", not a multiple of " + k);
                }
                lex.expect(Kind.RBRACKET, "']'");
                return Arrays.copyOf(a, n);
            }
        }
    }

    private Boolean bool(String what) throws VrmlException {
        if (lex.peekWord("TRUE")) {
            lex.word("TRUE");
            return Boolean.TRUE;
        }
        if (lex.peekWord("FALSE")) {
            lex.word("FALSE");
            return Boolean.FALSE;
        }
        throw lex.errorHere("expected TRUE or FALSE for " + what + " but found " + lex.tokenText());
    }

    private int[] image(String what) throws VrmlException {
        SourcePos at = lex.tokenPos();
        int w = lex.integer(what + " width");
        int h = lex.integer(what + " height");
        int c = lex.integer(what + " components");
        if (w < 0 || h < 0 || c < 0 || c > 4) {
            throw new VrmlException(at.file(), at.line(), at.column(), what + ": bad image size " + w + " x " + h
                    + " x " + c);
        }
        if ((long) w * h > limits.maxTexturePixels()) {
            throw new VrmlException(at.file(), at.line(), at.column(), what + ": " + w + " x " + h
                    + " pixels, over the limit of "
                    + VrmlLimits.count(limits.maxTexturePixels()) + " pixels");
        }
        int[] out = new int[3 + w * h];
        out[0] = w;
        out[1] = h;
        out[2] = c;
        for (int i = 0; i < w * h; i++) {
            out[3 + i] = lex.integer(what + " pixel " + i);
        }
        return out;
    }

    private VrmlNode sfNode(String what) throws VrmlException {
        if (lex.peek() != Kind.WORD) {
            throw lex.errorHere("expected " + what + " (a node, USE or NULL) but found " + lex.tokenText());
        }
        if (lex.peekWord("PROTO") || lex.peekWord("EXTERNPROTO") || lex.peekWord("ROUTE")) {
            throw lex.errorHere("expected " + what + " (a node) but found " + lex.tokenText());
        }
        return parser.nodeStatement();
    }

    private List<VrmlNode> mfNode(String what) throws VrmlException {
        List<VrmlNode> out = new ArrayList<>();
        if (lex.peekIs(Kind.LBRACKET)) {
            SourcePos open = lex.tokenPos();
            lex.expect(Kind.LBRACKET, "'['");
            while (!lex.peekIs(Kind.RBRACKET)) {
                if (lex.peek() == Kind.EOF) {
                    throw lex.errorHere("end of file in " + what + " (list opened at line " + open.line()
                            + ", column " + open.column() + "): missing ']'");
                }
                if (lex.peekWord("NULL")) {
                    lex.word("NULL");
                    continue;
                }
                if (lex.peekWord("ROUTE")) {
                    parser.route();
                    continue;
                }
                VrmlNode n = sfNode(what);
                if (n != null) {
                    out.add(n);
                }
            }
            lex.expect(Kind.RBRACKET, "']'");
        } else if (lex.peekWord("NULL")) {
            lex.word("NULL");
        } else {
            VrmlNode n = sfNode(what);
            if (n != null) {
                out.add(n);
            }
        }
        return List.copyOf(out);
    }
}
