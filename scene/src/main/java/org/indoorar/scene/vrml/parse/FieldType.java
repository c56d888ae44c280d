package org.indoorar.scene.vrml.parse;

/**
 * The VRML97 field types, and the Java value each is parsed to:
 * SFBool {@code Boolean}; SFInt32 {@code Integer}; SFFloat and SFTime {@code Double};
 * SFString {@code String}; SFVec2f, SFVec3f, SFColor, SFRotation {@code double[]} of 2, 3, 3, 4;
 * SFImage {@code int[]} (width, height, components, pixels...); SFNode {@link VrmlNode} or null;
 * MFInt32 {@code int[]}; MFFloat, MFTime, MFVec2f, MFVec3f, MFColor, MFRotation flat {@code double[]};
 * MFString {@code List<String>}; MFNode {@code List<VrmlNode>}.
 */
public enum FieldType {
    SFBool(1), SFInt32(1), SFFloat(1), SFTime(1), SFString(1), SFVec2f(2), SFVec3f(3), SFColor(3),
    SFRotation(4), SFImage(1), SFNode(1),
    MFInt32(1), MFFloat(1), MFTime(1), MFString(1), MFVec2f(2), MFVec3f(3), MFColor(3), MFRotation(4),
    MFNode(1);

    private final int components;

    FieldType(int components) {
        this.components = components;
    }

    /** Numbers per element for the vector types; 1 otherwise. */
    public int components() {
        return components;
    }

    /** True for the multiple-valued types. */
    public boolean isMulti() {
        return name().startsWith("MF");
    }

    /** The type's name as written in VRML, or null when {@code s} is none. */
    public static FieldType parse(String s) {
        for (FieldType t : values()) {
            if (t.name().equals(s)) {
                return t;
            }
        }
        return null;
    }
}
