/**
 * The JAXB binding of the marker library file, format 2 ({@code urn:indoorar:marker-library:2}).
 * These mutable classes exist only to read and write the file; the rest of the program uses the
 * immutable {@link org.indoorar.config.library.MarkerLibrary} and
 * {@link org.indoorar.config.library.MarkerEntry}.
 */
@XmlSchema(namespace = MarkerLibraryXml.NAMESPACE, elementFormDefault = XmlNsForm.QUALIFIED,
        attributeFormDefault = XmlNsForm.UNQUALIFIED)
@XmlAccessorType(XmlAccessType.FIELD)
package org.indoorar.config.library.xml;

import jakarta.xml.bind.annotation.XmlAccessType;
import jakarta.xml.bind.annotation.XmlAccessorType;
import jakarta.xml.bind.annotation.XmlNsForm;
import jakarta.xml.bind.annotation.XmlSchema;
import org.indoorar.config.library.MarkerLibraryXml;
