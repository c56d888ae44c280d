package org.indoorar.config.library;

import jakarta.xml.bind.JAXBContext;
import jakarta.xml.bind.JAXBException;
import jakarta.xml.bind.Marshaller;
import jakarta.xml.bind.Unmarshaller;
import jakarta.xml.bind.ValidationEvent;
import jakarta.xml.bind.ValidationEventLocator;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.Reader;
import java.io.StringReader;
import java.math.BigInteger;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParserFactory;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import javax.xml.transform.sax.SAXSource;
import javax.xml.validation.Schema;
import javax.xml.validation.SchemaFactory;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.xml.XmlMarker;
import org.indoorar.config.library.xml.XmlMarkerLibrary;
import org.indoorar.config.library.xml.XmlVec;
import org.xml.sax.InputSource;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.XMLReader;

/**
 * Reads and writes marker library files, format 2 (namespace {@value #NAMESPACE}).
 *
 * <p>Loading validates the file against the XSD ({@value #SCHEMA_RESOURCE}) and then checks the
 * geometry of every marker; every problem found is reported with file, line, column and marker, all
 * at once. A file is read once, at most {@link #MAX_FILE_BYTES}; a DOCTYPE is refused (no DTD, no
 * entities, nothing read from elsewhere). Saving writes a schema-valid file through a temporary file in the same folder and an
 * atomic move, so a crash never leaves a half-written library in place of a good one.
 *
 * <p>Thread-safe: the JAXB context and schema are shared; marshallers are created per call.
 */
public final class MarkerLibraryXml {

    public static final String NAMESPACE = "urn:indoorar:marker-library:2";
    public static final String SCHEMA_RESOURCE = "/org/indoorar/config/library/marker-library-2.xsd";

    /**
     * The largest marker library file read: 4 MiB. A marker takes about 700 bytes, and the largest
     * ArUco dictionary has 1,024 ids, so a real library is well under 1 MiB; a larger file is not
     * a library (a video, {@code /dev/zero}) and is refused before it fills the memory.
     */
    public static final int MAX_FILE_BYTES = 4 << 20;

    private static final JAXBContext CONTEXT;
    private static final Schema SCHEMA;

    static {
        try {
            CONTEXT = JAXBContext.newInstance(XmlMarkerLibrary.class);
            SchemaFactory sf = SchemaFactory.newInstance(XMLConstants.W3C_XML_SCHEMA_NS_URI);
            URL xsd = MarkerLibraryXml.class.getResource(SCHEMA_RESOURCE);
            if (xsd == null) {
                throw new IllegalStateException("schema resource missing: " + SCHEMA_RESOURCE);
            }
            SCHEMA = sf.newSchema(xsd);
        } catch (JAXBException | SAXException e) {
            throw new ExceptionInInitializerError(e);
        }
    }

    private MarkerLibraryXml() {
    }

    /** The library schema, for tools that validate other files against it. */
    public static Schema schema() {
        return SCHEMA;
    }

    /** The XSD's text, as shipped with the program. */
    public static String schemaText() throws IOException {
        try (InputStream in = MarkerLibraryXml.class.getResourceAsStream(SCHEMA_RESOURCE)) {
            return new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8);
        }
    }

    /**
     * Loads and validates a library.
     *
     * @throws MarkerLibraryException with every problem found (file, line, column, marker, what)
     */
    public static MarkerLibrary load(Path file) throws MarkerLibraryException {
        checkReadable(file);
        return parse(file, LibraryBytes.read(file, MAX_FILE_BYTES));
    }

    /** Parses and checks the bytes of a library file; {@code display} names it in messages. */
    static MarkerLibrary parse(Path display, byte[] bytes) throws MarkerLibraryException {
        String text = LibraryBytes.text(display, bytes);
        List<MarkerStart> starts = scan(display, text);

        List<Problem> problems = new ArrayList<>();
        XmlMarkerLibrary xml = unmarshal(display, text, starts, problems);
        MarkerLibrary library = xml == null ? null : toDomain(display, xml, problems);
        if (!problems.isEmpty() || library == null) {
            if (problems.isEmpty()) {
                problems.add(new Problem(display, 0, 0, null, "the file could not be read as a marker library"));
            }
            problems.sort((a, b) -> a.line() != b.line() ? Integer.compare(a.line(), b.line())
                    : Integer.compare(a.column(), b.column()));
            throw new MarkerLibraryException(problems);
        }
        return library;
    }

    /** Checks a library file, returning its problems (empty when it is valid). */
    public static List<Problem> validate(Path file) {
        try {
            load(file);
            return List.of();
        } catch (MarkerLibraryException e) {
            return e.problems();
        }
    }

    /** Saves a library atomically: a temporary file in the same folder, validated, then moved over {@code file}. */
    public static void save(MarkerLibrary library, Path file) throws IOException {
        if (file == null) {
            throw new IllegalArgumentException("no file name given");
        }
        XmlMarkerLibrary xml = toXml(library);
        AtomicFiles.write(file, tmp -> {
            try (OutputStream out = Files.newOutputStream(tmp)) {
                Marshaller m = CONTEXT.createMarshaller();
                m.setProperty(Marshaller.JAXB_FORMATTED_OUTPUT, Boolean.TRUE);
                m.setProperty(Marshaller.JAXB_ENCODING, "UTF-8");
                m.setSchema(SCHEMA);
                m.marshal(xml, out);
            } catch (JAXBException e) {
                throw new IOException("could not write the marker library " + file + ": " + rootMessage(e), e);
            }
        });
    }

    // ---------------------------------------------------------------- reading

    private static void checkReadable(Path file) throws MarkerLibraryException {
        if (file == null || file.toString().isBlank()) {
            throw new MarkerLibraryException(List.of(new Problem(null, 0, 0, null, "no file name given")));
        }
        if (!Files.exists(file)) {
            throw new MarkerLibraryException(List.of(new Problem(file, 0, 0, null, "no such file")));
        }
        if (Files.isDirectory(file)) {
            throw new MarkerLibraryException(List.of(new Problem(file, 0, 0, null,
                    "is a directory, not a marker library file")));
        }
        if (!Files.isReadable(file)) {
            throw new MarkerLibraryException(List.of(new Problem(file, 0, 0, null, "cannot be read (permissions)")));
        }
    }

    /** Where a Marker element starts, and its MarkerId text if any, to name markers in messages. */
    private record MarkerStart(int line, String id) {
    }

    /**
     * A first pass over the file with StAX: a clear message on non-XML files and wrong roots or
     * namespaces, and the start line and id of every Marker element.
     */
    private static List<MarkerStart> scan(Path file, String text) throws MarkerLibraryException {
        List<MarkerStart> starts = new ArrayList<>();
        XMLInputFactory f = XMLInputFactory.newFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        try (Reader in = new StringReader(text)) {
            XMLStreamReader r = f.createXMLStreamReader(in);
            try {
                while (r.hasNext()) {
                    int ev = r.next();
                    if (ev == XMLStreamConstants.DTD) {
                        // LibraryBytes finds a DOCTYPE where it starts; this is the parser's word for one it missed
                        throw new MarkerLibraryException(List.of(new Problem(file, r.getLocation().getLineNumber(),
                                r.getLocation().getColumnNumber(), null, LibraryBytes.NO_DOCTYPE)));
                    }
                    if (ev == XMLStreamConstants.START_ELEMENT) {
                        String ns = r.getNamespaceURI();
                        String name = r.getLocalName();
                        int line = r.getLocation().getLineNumber();
                        int col = r.getLocation().getColumnNumber();
                        if (!"MarkerLibrary".equals(name) || !NAMESPACE.equals(ns)) {
                            // (root checked below)
                            String found = (ns == null || ns.isEmpty() ? "" : "{" + ns + "}") + name;
                            String hint = "MarkerLibrary".equals(name) && (ns == null || ns.isEmpty())
                                    ? "; a file in the thesis's format can be converted with 'indoorar library import-legacy'"
                                    : "";
                            String what = ns == null || ns.isEmpty() ? found + " without a namespace" : found;
                            throw new MarkerLibraryException(List.of(new Problem(file, line, col, null,
                                    "the root element must be MarkerLibrary in namespace " + NAMESPACE
                                            + ", found " + what + hint)));
                        }
                        scanMarkers(r, starts);
                        return starts;
                    }
                }
            } finally {
                r.close();
            }
        } catch (XMLStreamException e) {
            int line = e.getLocation() == null ? 0 : e.getLocation().getLineNumber();
            int col = e.getLocation() == null ? 0 : e.getLocation().getColumnNumber();
            throw new MarkerLibraryException(new Problem(file, Math.max(line, 0), Math.max(col, 0), null,
                    "not well-formed XML: " + cleanStaxMessage(e.getMessage())), e);
        } catch (IOException e) {
            throw new MarkerLibraryException(new Problem(file, 0, 0, null, "cannot be read: " + e.getMessage()), e);
        } catch (MarkerLibraryException e) {
            throw e;
        } catch (RuntimeException e) {
            throw parserFailed(file, e);
        }
        throw new MarkerLibraryException(List.of(new Problem(file, 1, 1, null, "no XML element in the file")));
    }

    private static void scanMarkers(XMLStreamReader r, List<MarkerStart> starts) throws XMLStreamException {
        int depth = 1;
        int markerLine = -1;
        boolean inId = false;
        StringBuilder id = new StringBuilder();
        while (r.hasNext()) {
            int ev = r.next();
            if (ev == XMLStreamConstants.START_ELEMENT) {
                depth++;
                if (depth == 2 && "Marker".equals(r.getLocalName())) {
                    markerLine = r.getLocation().getLineNumber();
                    id.setLength(0);
                } else if (depth == 3 && "MarkerId".equals(r.getLocalName())) {
                    inId = true;
                }
            } else if (ev == XMLStreamConstants.CHARACTERS && inId) {
                id.append(r.getText());
            } else if (ev == XMLStreamConstants.END_ELEMENT) {
                if (depth == 3) {
                    inId = false;
                }
                if (depth == 2 && markerLine > 0) {
                    starts.add(new MarkerStart(markerLine, id.toString().trim()));
                    markerLine = -1;
                }
                depth--;
            }
        }
    }

    private static String markerAtLine(List<MarkerStart> starts, int line) {
        String found = null;
        for (int i = 0; i < starts.size(); i++) {
            if (starts.get(i).line() <= line) {
                String id = starts.get(i).id();
                found = "marker #" + (i + 1) + (id.isEmpty() ? "" : " (id " + id + ")");
            }
        }
        return found;
    }

    private static XmlMarkerLibrary unmarshal(Path file, String text, List<MarkerStart> starts, List<Problem> problems)
            throws MarkerLibraryException {
        try (Reader in = new StringReader(text)) {
            SAXParserFactory spf = SAXParserFactory.newInstance();
            spf.setNamespaceAware(true);
            spf.setFeature("http://apache.org/xml/features/disallow-doctype-decl", true);
            spf.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
            XMLReader reader = spf.newSAXParser().getXMLReader();
            InputSource source = new InputSource(in);
            source.setSystemId(file.toUri().toString());

            Unmarshaller u = CONTEXT.createUnmarshaller();
            u.setSchema(SCHEMA);
            List<ValidationEvent> events = new ArrayList<>();
            u.setEventHandler(ev -> {
                events.add(ev);
                return ev.getSeverity() != ValidationEvent.FATAL_ERROR;
            });
            XmlMarkerLibrary result;
            try {
                result = (XmlMarkerLibrary) u.unmarshal(new SAXSource(reader, source));
            } catch (jakarta.xml.bind.UnmarshalException e) {
                result = null;
                if (events.isEmpty()) {
                    problems.add(new Problem(file, 0, 0, null, "not a valid marker library: " + rootMessage(e)));
                }
            }
            for (ValidationEvent ev : events) {
                ValidationEventLocator loc = ev.getLocator();
                int line = loc == null ? 0 : Math.max(loc.getLineNumber(), 0);
                int col = loc == null ? 0 : Math.max(loc.getColumnNumber(), 0);
                problems.add(new Problem(file, line, col, markerAtLine(starts, line), cleanSchemaMessage(ev.getMessage())));
            }
            return problems.isEmpty() ? result : null;
        } catch (IOException | SAXException | ParserConfigurationException | JAXBException e) {
            throw new MarkerLibraryException(new Problem(file, 0, 0, null, "cannot be read: " + rootMessage(e)), e);
        } catch (RuntimeException e) {
            throw parserFailed(file, e);
        }
    }

    /**
     * The JDK's XML parser fails on some broken files with an exception of its own instead of a
     * parse error (a DTD scanner that cannot find its message: MissingResourceException): the
     * file is still what is wrong.
     */
    private static MarkerLibraryException parserFailed(Path file, RuntimeException e) {
        return new MarkerLibraryException(new Problem(file, 0, 0, null,
                "not well-formed XML (the XML parser gave up: " + e + ")"), e);
    }

    private static String markerName(XmlMarker m, int index) {
        String pos = "marker #" + (index + 1);
        return m.markerId == null ? pos : pos + " (id " + m.markerId + ")";
    }

    private static MarkerLibrary toDomain(Path file, XmlMarkerLibrary xml, List<Problem> problems) {
        int rootLine = line(xml.locator);
        int rootCol = column(xml.locator);
        String dictName = xml.dictionary == null ? ArucoDictionary.DEFAULT.name() : xml.dictionary;
        Optional<ArucoDictionary> dict = ArucoDictionary.byName(dictName);
        if (dict.isEmpty()) {
            problems.add(new Problem(file, rootLine, rootCol, null, "unknown dictionary '" + dictName
                    + "'; use an OpenCV predefined dictionary name such as DICT_4X4_50, DICT_5X5_1000 or DICT_6X6_250"));
        }
        List<MarkerEntry> entries = new ArrayList<>();
        Map<Integer, String> firstById = new HashMap<>();
        for (int i = 0; i < xml.markers.size(); i++) {
            XmlMarker xm = xml.markers.get(i);
            String name = markerName(xm, i);
            int ml = line(xm.locator);
            int mc = column(xm.locator);
            int before = problems.size();
            BigInteger bigId = xm.markerId;
            int id = -1;
            if (bigId.bitLength() > 31) {
                problems.add(new Problem(file, ml, mc, name, "MarkerId " + bigId + " is far too large"));
            } else {
                id = bigId.intValue();
                if (dict.isPresent() && !dict.get().isValidId(id)) {
                    problems.add(new Problem(file, ml, mc, name, "MarkerId " + id + " is not in " + dict.get()
                            + ", whose ids are 0 to " + (dict.get().size() - 1)));
                }
                String first = firstById.putIfAbsent(id, name);
                if (first != null) {
                    problems.add(new Problem(file, ml, mc, name, "MarkerId " + id + " is already used by " + first));
                }
            }
            Vec3 location = finite(file, name, "AbsoluteLocationInWorld", xm.absoluteLocationInWorld, problems);
            Vec3 normal = finite(file, name, "NormalVector", xm.normalVector, problems);
            Vec3 up = finite(file, name, "UpDirection", xm.upDirection, problems);
            Vec3 direction = finite(file, name, "DirectionVector", xm.directionVector, problems);
            Vec3 translation = xm.translation == null ? Vec3.ZERO
                    : finite(file, name, "Translation", xm.translation, problems);
            Vec3 rotation = xm.rotation == null ? Vec3.ZERO : finite(file, name, "Rotation", xm.rotation, problems);
            Vec3 scale = xm.scale == null ? Vec3.ONE : finite(file, name, "Scale", xm.scale, problems);
            if (normal != null && normal.length() < 1e-9) {
                problems.add(at(file, xm.normalVector, name, "NormalVector is zero; it must point out of the wall"));
                normal = null;
            }
            if (up != null && up.length() < 1e-9) {
                problems.add(at(file, xm.upDirection, name, "UpDirection is zero; it must be the printed up arrow"));
                up = null;
            }
            if (normal != null && up != null) {
                double deg = Math.toDegrees(up.angle(normal));
                double off = Math.min(deg, 180 - deg);
                if (off < MarkerEntry.MIN_UP_NORMAL_ANGLE_DEG) {
                    problems.add(at(file, xm.upDirection, name, String.format(Locale.ROOT,
                            "UpDirection is %.1f degrees from the NormalVector's line; it must be at least %.0f degrees away "
                                    + "(the up arrow lies in the wall)", off, MarkerEntry.MIN_UP_NORMAL_ANGLE_DEG)));
                }
            }
            if (problems.size() > before) {
                continue;
            }
            try {
                entries.add(new MarkerEntry(id, xm.linkId, xm.caption, xm.patternSideDimension, location, normal, up,
                        direction, translation, rotation, scale, xm.note));
            } catch (IllegalArgumentException e) {
                problems.add(new Problem(file, ml, mc, name, e.getMessage()));
            }
        }
        if (!problems.isEmpty() || dict.isEmpty()) {
            return null;
        }
        return new MarkerLibrary(xml.crs, dict.get(), entries);
    }

    private static Vec3 finite(Path file, String marker, String what, XmlVec v, List<Problem> problems) {
        Vec3 value = v.toVec3();
        if (value == null) {
            problems.add(at(file, v, marker, what + " needs the attributes x, y and z"));
            return null;
        }
        for (String axis : new String[] {"x", "y", "z"}) {
            double c = axis.equals("x") ? value.x() : axis.equals("y") ? value.y() : value.z();
            if (!Double.isFinite(c)) {
                problems.add(at(file, v, marker, what + " " + axis + " is " + c + "; coordinates must be finite numbers"));
                return null;
            }
        }
        return value;
    }

    private static Problem at(Path file, XmlVec v, String marker, String message) {
        return new Problem(file, line(v.locator), column(v.locator), marker, message);
    }

    private static int line(Locator l) {
        return l == null ? 0 : Math.max(l.getLineNumber(), 0);
    }

    private static int column(Locator l) {
        return l == null ? 0 : Math.max(l.getColumnNumber(), 0);
    }

    // ---------------------------------------------------------------- writing

    private static XmlMarkerLibrary toXml(MarkerLibrary lib) throws IOException {
        for (MarkerEntry e : lib.markers()) {
            requireXmlText("LinkID", e, e.linkId());
            requireXmlText("Caption", e, e.caption());
            requireXmlText("Note", e, e.note());
        }
        XmlMarkerLibrary x = new XmlMarkerLibrary();
        x.crs = lib.crs();
        x.dictionary = lib.dictionary().name();
        for (MarkerEntry e : lib.markers()) {
            XmlMarker m = new XmlMarker();
            m.markerId = BigInteger.valueOf(e.markerId());
            m.linkId = e.linkId();
            m.caption = e.caption();
            m.patternSideDimension = e.sideMm();
            m.absoluteLocationInWorld = new XmlVec(e.location());
            m.normalVector = new XmlVec(e.normal());
            m.upDirection = new XmlVec(e.up());
            m.directionVector = new XmlVec(e.direction());
            m.translation = new XmlVec(e.translation());
            m.rotation = new XmlVec(e.rotation());
            m.scale = new XmlVec(e.scale());
            m.note = e.note();
            x.markers.add(m);
        }
        return x;
    }

    /** XML 1.0 cannot hold most control characters: refuse them rather than write an unreadable file. */
    private static void requireXmlText(String what, MarkerEntry e, String text) throws IOException {
        if (text == null) {
            return;
        }
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' || c == 0xFFFE || c == 0xFFFF) {
                throw new IOException(String.format(Locale.ROOT,
                        "marker id %d: the %s holds the control character U+%04X, which an XML file cannot hold",
                        e.markerId(), what, (int) c));
            }
        }
    }

    // ---------------------------------------------------------------- messages

    /** Xerces prefixes schema messages with a rule code ("cvc-complex-type.2.4.a: "); drop it. */
    static String cleanSchemaMessage(String msg) {
        if (msg == null) {
            return "invalid";
        }
        String m = msg.replaceFirst("^cvc-[\\w.-]+:\\s*", "");
        return m.replace("'{\"" + NAMESPACE + "\":", "'{").replace("\"" + NAMESPACE + "\":", "");
    }

    private static String cleanStaxMessage(String msg) {
        if (msg == null) {
            return "unreadable";
        }
        int i = msg.indexOf("Message: ");
        return i >= 0 ? msg.substring(i + "Message: ".length()).trim() : msg.trim();
    }

    private static String rootMessage(Throwable t) {
        Throwable c = t;
        while (c.getCause() != null && c.getCause() != c) {
            c = c.getCause();
        }
        return c.getMessage() == null ? c.toString() : c.getMessage();
    }
}
