package org.indoorar.scene.vrml.parse;

import org.indoorar.scene.vrml.SourcePos;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlLimits;

/**
 * The nodes one conversion may create, in all the files it parses: every node read and every
 * node of every PROTO instance's copy counts, so a PROTO whose body instances the PROTO before it
 * twice, level after level, stops at the limit instead of doubling on. Also carries the other
 * limits the parser keeps (nesting, file size, PixelTexture pixels). Not thread-safe: one per
 * conversion.
 */
public final class NodeBudget {

    private final VrmlLimits limits;
    private long nodes;

    public NodeBudget(VrmlLimits limits) {
        this.limits = limits;
    }

    /** A budget of {@link VrmlLimits#DEFAULT}. */
    public static NodeBudget defaults() {
        return new NodeBudget(VrmlLimits.DEFAULT);
    }

    public VrmlLimits limits() {
        return limits;
    }

    /** Nodes created so far. */
    public long nodes() {
        return nodes;
    }

    /** Counts one more node, made at {@code at}; fails past the limit. */
    void spend(SourcePos at) throws VrmlException {
        if (++nodes > limits.maxNodes()) {
            throw new VrmlException(at.file(), at.line(), at.column(), "the scene makes more than "
                    + VrmlLimits.count(limits.maxNodes())
                    + " nodes (each PROTO instance's copy counts), the limit of one conversion");
        }
    }

    /** Fails when {@code n} holds nodes nested deeper than the limit. */
    void checkHeight(VrmlNode n, SourcePos at) throws VrmlException {
        if (n.height() > limits.maxNesting()) {
            throw nestedTooDeep(at);
        }
    }

    VrmlException nestedTooDeep(SourcePos at) {
        return new VrmlException(at.file(), at.line(), at.column(), "nodes nested more than " + limits.maxNesting()
                + " deep, the limit");
    }
}
