package org.indoorar.config.library.xml;

import jakarta.xml.bind.annotation.XmlAttribute;
import jakarta.xml.bind.annotation.XmlElement;
import jakarta.xml.bind.annotation.XmlRootElement;
import jakarta.xml.bind.annotation.XmlTransient;
import java.util.ArrayList;
import java.util.List;
import org.glassfish.jaxb.core.annotation.XmlLocation;
import org.xml.sax.Locator;

/** JAXB binding of the root element {@code MarkerLibrary}. */
@XmlRootElement(name = "MarkerLibrary")
public class XmlMarkerLibrary {
    @XmlAttribute(name = "crs")
    public String crs;

    @XmlAttribute(name = "dictionary")
    public String dictionary;

    @XmlElement(name = "Marker")
    public List<XmlMarker> markers = new ArrayList<>();

    @XmlLocation
    @XmlTransient
    public Locator locator;
}
