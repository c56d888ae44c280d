package org.indoorar.config.library.xml;

import jakarta.xml.bind.annotation.XmlAttribute;
import jakarta.xml.bind.annotation.XmlTransient;
import org.glassfish.jaxb.core.annotation.XmlLocation;
import org.indoorar.common.geom.Vec3;
import org.xml.sax.Locator;

/** JAXB binding of a 3D value: attributes x, y, z. */
public class XmlVec {
    @XmlAttribute(name = "x", required = true)
    public Double x;

    @XmlAttribute(name = "y", required = true)
    public Double y;

    @XmlAttribute(name = "z", required = true)
    public Double z;

    @XmlLocation
    @XmlTransient
    public Locator locator;

    public XmlVec() {
    }

    public XmlVec(Vec3 v) {
        this.x = v.x();
        this.y = v.y();
        this.z = v.z();
    }

    /** The value, or null when an attribute is missing (the schema reports that). */
    public Vec3 toVec3() {
        if (x == null || y == null || z == null) {
            return null;
        }
        return new Vec3(x, y, z);
    }
}
