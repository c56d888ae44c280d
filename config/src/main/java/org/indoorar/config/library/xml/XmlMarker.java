package org.indoorar.config.library.xml;

import jakarta.xml.bind.annotation.XmlElement;
import jakarta.xml.bind.annotation.XmlTransient;
import jakarta.xml.bind.annotation.XmlType;
import java.math.BigInteger;
import org.glassfish.jaxb.core.annotation.XmlLocation;
import org.xml.sax.Locator;

/** JAXB binding of one {@code Marker} element, in the schema's element order. */
@XmlType(name = "Marker", propOrder = {"markerId", "linkId", "caption", "patternSideDimension",
        "absoluteLocationInWorld", "normalVector", "upDirection", "directionVector",
        "translation", "rotation", "scale", "note"})
public class XmlMarker {
    @XmlElement(name = "MarkerId", required = true)
    public BigInteger markerId;

    @XmlElement(name = "LinkID", required = true)
    public String linkId;

    @XmlElement(name = "Caption", required = true)
    public String caption;

    @XmlElement(name = "PatternSideDimension", required = true)
    public Double patternSideDimension;

    @XmlElement(name = "AbsoluteLocationInWorld", required = true)
    public XmlVec absoluteLocationInWorld;

    @XmlElement(name = "NormalVector", required = true)
    public XmlVec normalVector;

    @XmlElement(name = "UpDirection", required = true)
    public XmlVec upDirection;

    @XmlElement(name = "DirectionVector", required = true)
    public XmlVec directionVector;

    @XmlElement(name = "Translation")
    public XmlVec translation;

    @XmlElement(name = "Rotation")
    public XmlVec rotation;

    @XmlElement(name = "Scale")
    public XmlVec scale;

    @XmlElement(name = "Note")
    public String note;

    @XmlLocation
    @XmlTransient
    public Locator locator;
}
