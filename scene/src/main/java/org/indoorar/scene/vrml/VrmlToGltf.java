package org.indoorar.scene.vrml;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.indoorar.gltf.AlphaMode;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Light;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Node;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;
import org.indoorar.gltf.PrimitiveMode;
import org.indoorar.gltf.Texture;
import org.joml.Matrix3d;
import org.joml.Matrix4d;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * Converts a parsed VRML97 scene to glTF 2.0.
 *
 * <p>Transforms are baked: every vertex is transformed to the model frame in double precision,
 * the origin is subtracted, and only then is it rounded to a float, so a model in world
 * coordinates keeps millimetres. The glTF keeps the VRML hierarchy of DEF-named grouping nodes
 * (their names are the element ids), each with an identity transform; unnamed groups are merged
 * into their parent. Each Shape becomes a mesh node (named by the Shape's or its geometry's DEF
 * name when there is one).
 *
 * <p>Frames: the VRML model frame is y-up like glTF; the glTF point (x, y, z) is the model point
 * (x + ox, y + oy, z + oz) for the origin o. The origin is written as {@link Origin} with
 * E = ox, N = -oz, H = oy (the site-frame convention: model x east, y up, z south).
 *
 * <p>Materials map to metallic-roughness PBR: diffuseColor to base colour, transparency to alpha
 * (BLEND), emissiveColor to emissive, shininess to roughness = 1 - shininess, solid FALSE to
 * doubleSided. Colours are written unchanged. Textures (ImageTexture, PixelTexture) are embedded
 * (GIF and other formats re-encoded as PNG); TextureTransform is baked into the texture
 * coordinates.
 *
 * <p>Not thread-safe: one converter per conversion.
 */
public final class VrmlToGltf {

    private final ConvertOptions options;
    private final List<VrmlWarning> warnings = new ArrayList<>();
    private final Map<Path, VrmlScene> inlineCache = new HashMap<>();
    private final Deque<Path> inlineStack = new ArrayDeque<>();
    private final List<ShapeInstance> shapes = new ArrayList<>();
    private final List<LightInstance> lights = new ArrayList<>();
    private final Map<MaterialKey, Integer> materials = new HashMap<>();
    private final Map<Object, Texture> textures = new HashMap<>();
    private final Map<String, Boolean> warnedTypes = new HashMap<>();
    private GltfBuilder gltf;
    private double ox;
    private double oy;
    private double oz;
    private long triangles;
    private long segments;
    private long pointCount;
    private final List<String> named = new ArrayList<>();

    /** A glTF node being assembled. */
    private static final class TNode {
        final String name;
        final List<TNode> children = new ArrayList<>();
        int mesh = -1;
        int light = -1;
        double[] translation;
        double[] rotation;
        Map<String, Object> extras;

        TNode(String name) {
            this.name = name;
        }
    }

    private record ShapeInstance(VrmlNode shape, Matrix4d m, TNode parent) {
    }

    private record LightInstance(VrmlNode light, Matrix4d m, TNode parent) {
    }

    private record MaterialKey(VrmlNode appearance, boolean doubleSided, boolean vertexColors, boolean unlitLines) {
    }

    private VrmlToGltf(ConvertOptions options) {
        this.options = options;
    }

    /**
     * Parses {@code in} and writes {@code out} (atomically: a failure keeps any previous file).
     *
     * @throws VrmlException for bad VRML input (file, line, column in the message)
     * @throws IOException   when a file cannot be read or written
     */
    public static ConversionReport convert(Path in, Path out, ConvertOptions options) throws IOException, VrmlException {
        VrmlScene scene = VrmlParser.parse(in);
        VrmlToGltf c = new VrmlToGltf(options);
        GltfBuilder b = c.build(scene);
        b.assetExtra("indoorar:source", in.getFileName().toString());
        b.write(out);
        return c.report();
    }

    /** Builds the glTF of a parsed scene without writing it. */
    public static GltfBuilder toGltf(VrmlScene scene, ConvertOptions options, List<VrmlWarning> warningsOut)
            throws IOException, VrmlException {
        VrmlToGltf c = new VrmlToGltf(options);
        GltfBuilder b = c.build(scene);
        warningsOut.addAll(c.warnings);
        return b;
    }

    private ConversionReport report() {
        return new ConversionReport(triangles, segments, pointCount, shapes.size(), List.copyOf(named),
                new double[] {ox, oy, oz}, List.copyOf(warnings));
    }

    private GltfBuilder build(VrmlScene scene) throws IOException, VrmlException {
        warnings.addAll(scene.warnings());
        TNode root = new TNode(null);
        if (scene.file() != null) {
            inlineStack.push(scene.file().toAbsolutePath().normalize());
        }
        for (VrmlNode n : scene.roots()) {
            walk(n, new Matrix4d(), root, 0);
        }
        chooseOrigin();
        gltf = new GltfBuilder().generator("IndoorAR VRML97 converter")
                .origin(new Origin(ox, -oz, oy, options.crs()));
        for (ShapeInstance s : shapes) {
            shape(s);
        }
        for (LightInstance l : lights) {
            light(l);
        }
        List<Integer> roots = new ArrayList<>();
        for (TNode c : root.children) {
            roots.add(emit(c));
        }
        gltf.addScene(scene.file() == null ? "scene" : scene.file().getFileName().toString(), roots);
        return gltf;
    }

    private int emit(TNode t) {
        List<Integer> kids = new ArrayList<>();
        for (TNode c : t.children) {
            kids.add(emit(c));
        }
        if (t.name != null) {
            named.add(t.name);
        }
        Node n = new Node(t.name, kids, t.translation, t.rotation, null, t.mesh, t.light, t.extras);
        return gltf.addNode(n);
    }

    // ---- pass 1: walk the scene graph ----

    private void walk(VrmlNode n, Matrix4d m, TNode parent, int depth) throws IOException, VrmlException {
        if (n == null) {
            return;
        }
        if (depth > 200) {
            throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(),
                    "nodes nested more than 200 deep (a USE of a node inside itself?)");
        }
        switch (n.typeName()) {
            case "Group", "Anchor", "Billboard", "Collision" -> {
                TNode g = group(n, parent);
                for (VrmlNode c : n.nodes("children")) {
                    walk(c, m, g, depth + 1);
                }
            }
            case "Transform" -> {
                Matrix4d mm = new Matrix4d(m).mul(transform(n));
                TNode g = group(n, parent);
                for (VrmlNode c : n.nodes("children")) {
                    walk(c, mm, g, depth + 1);
                }
            }
            case "Switch" -> {
                TNode g = group(n, parent);
                int which = n.int32("whichChoice", -1);
                List<VrmlNode> choice = n.nodes("choice");
                if (which >= 0 && which < choice.size()) {
                    walk(choice.get(which), m, g, depth + 1);
                }
            }
            case "LOD" -> {
                TNode g = group(n, parent);
                List<VrmlNode> levels = n.nodes("level");
                if (!levels.isEmpty()) {
                    walk(levels.get(0), m, g, depth + 1);
                }
                if (levels.size() > 1) {
                    warnOnce("LOD", n.pos(), "LOD: only the most detailed level is converted");
                }
            }
            case "Inline" -> inline(n, m, parent, depth);
            case "Shape" -> shapes.add(new ShapeInstance(n, new Matrix4d(m), parent));
            case "DirectionalLight", "PointLight", "SpotLight" -> lights.add(new LightInstance(n, new Matrix4d(m),
                    parent));
            case "Viewpoint" -> viewpoint(n, m, parent);
            case "Background", "Fog", "NavigationInfo", "Sound", "AudioClip", "Text", "FontStyle", "MovieTexture" ->
                    warnOnce(n.typeName(), n.pos(), n.typeName() + " is not converted");
            case "WorldInfo", "Script", "TimeSensor", "TouchSensor", "PlaneSensor", "SphereSensor", "CylinderSensor",
                 "ProximitySensor", "VisibilitySensor", "ColorInterpolator", "CoordinateInterpolator",
                 "NormalInterpolator", "OrientationInterpolator", "PositionInterpolator", "ScalarInterpolator" -> {
                // behaviour only: nothing to draw (Script and ROUTE warnings come from the parser)
            }
            default -> warnOnce("child:" + n.typeName(), n.pos(), n.typeName()
                    + " is not a child node; ignored where a child node is expected");
        }
    }

    private void warnOnce(String key, SourcePos pos, String message) {
        if (warnedTypes.putIfAbsent(key, Boolean.TRUE) == null) {
            warnings.add(new VrmlWarning(pos, message));
        }
    }

    /** A named group becomes a glTF node; an unnamed one is merged into its parent. */
    private static TNode group(VrmlNode n, TNode parent) {
        if (n.defName() == null) {
            return parent;
        }
        TNode g = new TNode(n.defName());
        parent.children.add(g);
        return g;
    }

    /** VRML's Transform: T C R SR S -SR -C. */
    static Matrix4d transform(VrmlNode n) {
        double[] t = n.vec("translation", 0, 0, 0);
        double[] c = n.vec("center", 0, 0, 0);
        double[] r = n.vec("rotation", 0, 0, 1, 0);
        double[] s = n.vec("scale", 1, 1, 1);
        double[] so = n.vec("scaleOrientation", 0, 0, 1, 0);
        Quaterniond qr = axisAngle(r);
        Quaterniond qs = axisAngle(so);
        return new Matrix4d().translate(t[0] + c[0], t[1] + c[1], t[2] + c[2]).rotate(qr).rotate(qs)
                .scale(s[0], s[1], s[2]).rotate(new Quaterniond(qs).conjugate()).translate(-c[0], -c[1], -c[2]);
    }

    static Quaterniond axisAngle(double[] r) {
        double l = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        if (l == 0 || r[3] == 0) {
            return new Quaterniond();
        }
        return new Quaterniond().fromAxisAngleRad(r[0] / l, r[1] / l, r[2] / l, r[3]);
    }

    private void inline(VrmlNode n, Matrix4d m, TNode parent, int depth) throws IOException, VrmlException {
        if (!options.followInlines()) {
            return;
        }
        Path base = n.pos().file() == null ? null : n.pos().file().toAbsolutePath().getParent();
        List<String> urls = n.strings("url");
        if (urls.isEmpty()) {
            return; // an empty Inline is legal and draws nothing
        }
        for (String url : urls) {
            String u = url.trim();
            if (u.matches("(?i)(https?|ftp|urn):.*")) {
                warnings.add(new VrmlWarning(n.pos(), "Inline " + u + ": only local files are read"));
                continue;
            }
            if (u.startsWith("file:")) {
                u = u.substring(5).replaceFirst("^//(localhost)?", "");
            }
            int hash = u.indexOf('#');
            if (hash >= 0) {
                u = u.substring(0, hash);
            }
            Path p = (base == null ? Path.of(u) : base.resolve(u)).toAbsolutePath().normalize();
            if (!Files.isRegularFile(p)) {
                continue;
            }
            if (inlineStack.contains(p)) {
                warnings.add(new VrmlWarning(n.pos(), "Inline " + url + " includes itself (cycle "
                        + cycleText(p) + "): not expanded again"));
                return;
            }
            VrmlScene sc = inlineCache.get(p);
            if (sc == null) {
                sc = VrmlParser.parse(p);
                inlineCache.put(p, sc);
                warnings.addAll(sc.warnings());
            }
            TNode g = group(n, parent);
            inlineStack.push(p);
            try {
                for (VrmlNode c : sc.roots()) {
                    walk(c, m, g, depth + 1);
                }
            } finally {
                inlineStack.pop();
            }
            return;
        }
        warnings.add(new VrmlWarning(n.pos(), "Inline: none of " + urls + " is a readable local file"));
    }

    private String cycleText(Path p) {
        StringBuilder sb = new StringBuilder();
        List<Path> stack = new ArrayList<>(inlineStack);
        java.util.Collections.reverse(stack);
        for (Path s : stack) {
            sb.append(s.getFileName()).append(" -> ");
        }
        return sb.append(p.getFileName()).toString();
    }

    private void viewpoint(VrmlNode n, Matrix4d m, TNode parent) {
        Vector3d pos = m.transformPosition(new Vector3d(n.vec("position", 0, 0, 10)[0], n.vec("position", 0, 0, 10)[1],
                n.vec("position", 0, 0, 10)[2]));
        Quaterniond q = new Quaterniond();
        m.getNormalizedRotation(q);
        q.mul(axisAngle(n.vec("orientation", 0, 0, 1, 0)));
        TNode v = new TNode(n.defName());
        v.translation = new double[] {pos.x - ox, pos.y - oy, pos.z - oz};
        // translation is fixed after the origin is known, see chooseOrigin
        v.rotation = new double[] {q.x, q.y, q.z, q.w};
        Map<String, Object> vp = new LinkedHashMap<>();
        vp.put("description", n.string("description", ""));
        vp.put("fieldOfView", n.number("fieldOfView", 0.785398));
        v.extras = Map.of("indoorar:viewpoint", vp);
        pendingViewpoints.add(new double[][] {{pos.x, pos.y, pos.z}});
        pendingViewpointNodes.add(v);
        parent.children.add(v);
    }

    private final List<double[][]> pendingViewpoints = new ArrayList<>();
    private final List<TNode> pendingViewpointNodes = new ArrayList<>();

    private void chooseOrigin() {
        double[] o = options.origin();
        if (o == null) {
            double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
            double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
            Vector3d v = new Vector3d();
            for (ShapeInstance s : shapes) {
                VrmlNode g = s.shape().node("geometry");
                VrmlNode coord = g == null ? null : g.node("coord");
                double[] pts = coord == null ? new double[] {0, 0, 0} : coord.doubles("point");
                int step = Math.max(1, pts.length / 3 / 64) * 3; // a sample is enough to decide
                for (int i = 0; i + 2 < pts.length; i += step) {
                    s.m().transformPosition(v.set(pts[i], pts[i + 1], pts[i + 2]));
                    min[0] = Math.min(min[0], v.x);
                    min[1] = Math.min(min[1], v.y);
                    min[2] = Math.min(min[2], v.z);
                    max[0] = Math.max(max[0], v.x);
                    max[1] = Math.max(max[1], v.y);
                    max[2] = Math.max(max[2], v.z);
                }
            }
            double reach = 0;
            for (int k = 0; k < 3; k++) {
                if (min[k] <= max[k]) {
                    reach = Math.max(reach, Math.max(Math.abs(min[k]), Math.abs(max[k])));
                }
            }
            o = reach > ConvertOptions.AUTO_ORIGIN_LIMIT
                    ? new double[] {Math.floor(min[0]), Math.floor(min[1]), Math.floor(min[2])}
                    : new double[] {0, 0, 0};
        }
        ox = o[0];
        oy = o[1];
        oz = o[2];
        for (int i = 0; i < pendingViewpointNodes.size(); i++) {
            double[] p = pendingViewpoints.get(i)[0];
            pendingViewpointNodes.get(i).translation = new double[] {p[0] - ox, p[1] - oy, p[2] - oz};
        }
    }

    // ---- pass 2: shapes and lights ----

    private void light(LightInstance li) {
        VrmlNode n = li.light();
        if (!n.bool("on", true)) {
            warnings.add(new VrmlWarning(n.pos(), n.typeName() + " is off: not converted"));
            return;
        }
        double[] c = n.vec("color", 1, 1, 1);
        float intensity = (float) n.number("intensity", 1);
        Light.Type type = switch (n.typeName()) {
            case "DirectionalLight" -> Light.Type.DIRECTIONAL;
            case "PointLight" -> Light.Type.POINT;
            default -> Light.Type.SPOT;
        };
        float range = type == Light.Type.DIRECTIONAL ? 0 : (float) n.number("radius", 100);
        float outer = (float) Math.min(Math.PI / 2, n.number("cutOffAngle", 0.785398));
        float inner = (float) Math.min(outer * 0.999, n.number("beamWidth", 1.570796));
        int l = gltf.addLight(new Light(n.defName(), type, new float[] {(float) c[0], (float) c[1], (float) c[2]},
                intensity, range, inner, outer));
        TNode t = new TNode(n.defName());
        t.light = l;
        Matrix4d m = li.m();
        if (type != Light.Type.POINT) {
            double[] d = n.vec("direction", 0, 0, -1);
            Vector3d dir = m.transformDirection(new Vector3d(d[0], d[1], d[2]));
            if (dir.lengthSquared() > 0) {
                dir.normalize();
                Quaterniond q = new Quaterniond().rotationTo(0, 0, -1, dir.x, dir.y, dir.z);
                t.rotation = new double[] {q.x, q.y, q.z, q.w};
            }
        }
        if (type != Light.Type.DIRECTIONAL) {
            double[] p = n.vec("location", 0, 0, 0);
            Vector3d v = m.transformPosition(new Vector3d(p[0], p[1], p[2]));
            t.translation = new double[] {v.x - ox, v.y - oy, v.z - oz};
        }
        li.parent().children.add(t);
    }

    private void shape(ShapeInstance si) throws IOException, VrmlException {
        VrmlNode shape = si.shape();
        VrmlNode geom = shape.node("geometry");
        if (geom == null) {
            return;
        }
        VrmlNode app = shape.node("appearance");
        String name = shape.defName() != null ? shape.defName() : geom.defName();
        Primitive prim;
        try {
            prim = switch (geom.typeName()) {
                case "IndexedFaceSet", "Box", "Sphere", "Cylinder", "Cone", "ElevationGrid", "Extrusion" ->
                        faces(geom, app, si.m());
                case "IndexedLineSet" -> lines(geom, app, si.m());
                case "PointSet" -> points(geom, app, si.m());
                case "Text" -> {
                    warnOnce("Text", geom.pos(), "Text is not converted (no font geometry)");
                    yield null;
                }
                default -> {
                    warnOnce("geom:" + geom.typeName(), geom.pos(), geom.typeName() + " is not a geometry node");
                    yield null;
                }
            };
        } catch (Mesher.BadIndexException | IllegalArgumentException e) {
            throw new VrmlException(geom.pos().file(), geom.pos().line(), geom.pos().column(), geom.typeName() + ": "
                    + e.getMessage());
        }
        if (prim == null) {
            return;
        }
        int mesh = gltf.addMesh(Mesh.of(name, prim));
        TNode t = new TNode(name);
        t.mesh = mesh;
        si.parent().children.add(t);
    }

    /** Coordinates of a geometry node's Coordinate, transformed by m, minus the origin. */
    private double[] transformed(double[] local, Matrix4d m) {
        double[] out = new double[local.length];
        Vector3d v = new Vector3d();
        for (int i = 0; i + 2 < local.length; i += 3) {
            m.transformPosition(v.set(local[i], local[i + 1], local[i + 2]));
            out[i] = v.x - ox;
            out[i + 1] = v.y - oy;
            out[i + 2] = v.z - oz;
        }
        return out;
    }

    private static double[] transformedNormals(double[] local, Matrix4d m) {
        if (local == null) {
            return null;
        }
        Matrix3d nm = new Matrix3d();
        m.normal(nm);
        double[] out = new double[local.length];
        Vector3d v = new Vector3d();
        for (int i = 0; i + 2 < local.length; i += 3) {
            nm.transform(v.set(local[i], local[i + 1], local[i + 2]));
            out[i] = v.x;
            out[i + 1] = v.y;
            out[i + 2] = v.z;
        }
        return out;
    }

    private Primitive faces(VrmlNode g, VrmlNode app, Matrix4d m) throws IOException, VrmlException,
            Mesher.BadIndexException {
        FaceSet local;
        boolean solid = g.bool("solid", true);
        switch (g.typeName()) {
            case "Box" -> {
                double[] s = g.vec("size", 2, 2, 2);
                local = Shapes.box(s[0], s[1], s[2]);
            }
            case "Sphere" -> local = Shapes.sphere(g.number("radius", 1));
            case "Cylinder" -> local = Shapes.cylinder(g.number("radius", 1), g.number("height", 2),
                    g.bool("side", true), g.bool("top", true), g.bool("bottom", true));
            case "Cone" -> local = Shapes.cone(g.number("bottomRadius", 1), g.number("height", 2), g.bool("side", true),
                    g.bool("bottom", true));
            case "ElevationGrid" -> local = Grids.elevationGrid(g);
            case "Extrusion" -> local = Grids.extrusion(g);
            default -> local = indexedFaceSet(g);
        }
        if (local == null || local.coordIndex().length == 0) {
            return null;
        }
        Texture tex = texture(app);
        double[] tc = local.texcoords();
        FaceSet.Binding texBind = local.texBind();
        if (tex != null && tc == null) {
            tc = defaultTexCoords(local.coords());
            texBind = FaceSet.Binding.BY_COORD;
        }
        if (tex == null) {
            tc = null;
        } else {
            tc = textureTransform(tc, app.node("textureTransform"));
        }
        boolean flip = m.determinant() < 0;
        FaceSet fs = new FaceSet(transformed(local.coords(), m), local.coordIndex(),
                transformedNormals(local.normals(), m), local.normalBind(), local.colors(), local.colorBind(), tc, texBind,
                local.ccw() != flip, local.convex(), local.creaseAngle());
        float alpha = alpha(app);
        MeshData md = Mesher.mesh(fs, alpha);
        if (md.indices().length == 0) {
            return null;
        }
        triangles += md.indices().length / 3;
        int mat = material(app, !solid, md.colors() != null, false, tex);
        return new Primitive(PrimitiveMode.TRIANGLES, md.positions(), md.normals(), md.texcoords(), md.colors(),
                md.indices(), mat);
    }

    private FaceSet indexedFaceSet(VrmlNode g) {
        VrmlNode coord = g.node("coord");
        if (coord == null) {
            warnOnce("ifs-no-coord", g.pos(), "IndexedFaceSet without coord: nothing to draw");
            return null;
        }
        double[] pts = coord.doubles("point");
        int[] ci = g.ints("coordIndex");
        VrmlNode normal = g.node("normal");
        VrmlNode color = g.node("color");
        VrmlNode texCoord = g.node("texCoord");
        boolean npv = g.bool("normalPerVertex", true);
        boolean cpv = g.bool("colorPerVertex", true);
        FaceSet.Binding nb = binding(npv, g.ints("normalIndex"));
        FaceSet.Binding cb = binding(cpv, g.ints("colorIndex"));
        int[] tci = g.ints("texCoordIndex");
        FaceSet.Binding tb = new FaceSet.Binding(true, tci.length == 0 ? null : tci);
        return new FaceSet(pts, ci, normal == null ? null : normal.doubles("vector"), nb,
                color == null ? null : color.doubles("color"), cb, texCoord == null ? null : texCoord.doubles("point"), tb,
                g.bool("ccw", true), g.bool("convex", true), g.number("creaseAngle", 0));
    }

    private static FaceSet.Binding binding(boolean perVertex, int[] index) {
        return new FaceSet.Binding(perVertex, index.length == 0 ? null : index);
    }

    /** VRML's default texture mapping: the bounding box's longest side is s, the second longest t. */
    static double[] defaultTexCoords(double[] xyz) {
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = 0; i + 2 < xyz.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                min[k] = Math.min(min[k], xyz[i + k]);
                max[k] = Math.max(max[k], xyz[i + k]);
            }
        }
        double[] size = {max[0] - min[0], max[1] - min[1], max[2] - min[2]};
        int s = 0;
        for (int k = 1; k < 3; k++) {
            if (size[k] > size[s]) {
                s = k;
            }
        }
        int t = -1;
        for (int k = 0; k < 3; k++) {
            if (k != s && (t < 0 || size[k] > size[t])) {
                t = k;
            }
        }
        double ss = size[s] == 0 ? 1 : size[s];
        double[] out = new double[xyz.length / 3 * 2];
        for (int i = 0, j = 0; i + 2 < xyz.length; i += 3, j += 2) {
            out[j] = (xyz[i + s] - min[s]) / ss;
            out[j + 1] = (xyz[i + t] - min[t]) / ss;
        }
        return out;
    }

    /** Applies a TextureTransform to VRML texture coordinates: Tc' = -C S R C T Tc. */
    static double[] textureTransform(double[] tc, VrmlNode tt) {
        if (tt == null || tc == null) {
            return tc;
        }
        double[] c = tt.vec("center", 0, 0);
        double rot = tt.number("rotation", 0);
        double[] s = tt.vec("scale", 1, 1);
        double[] t = tt.vec("translation", 0, 0);
        double cos = Math.cos(rot);
        double sin = Math.sin(rot);
        double[] out = new double[tc.length];
        for (int i = 0; i + 1 < tc.length; i += 2) {
            double u = tc[i] + t[0] + c[0];
            double v = tc[i + 1] + t[1] + c[1];
            double ru = cos * u - sin * v;
            double rv = sin * u + cos * v;
            out[i] = ru * s[0] - c[0];
            out[i + 1] = rv * s[1] - c[1];
        }
        return out;
    }

    private Primitive lines(VrmlNode g, VrmlNode app, Matrix4d m) throws Mesher.BadIndexException {
        VrmlNode coord = g.node("coord");
        if (coord == null) {
            return null;
        }
        double[] pts = transformed(coord.doubles("point"), m);
        int[] ci = g.ints("coordIndex");
        VrmlNode color = g.node("color");
        double[] cols = color == null ? null : color.doubles("color");
        boolean cpv = g.bool("colorPerVertex", true);
        int[] colIdx = g.ints("colorIndex");
        int n = pts.length / 3;
        float[] pos = new float[ci.length * 3];
        float[] col = cols == null ? null : new float[ci.length * 4];
        int[] idx = new int[ci.length * 2];
        int vc = 0;
        int ic = 0;
        int line = 0;
        int prev = -1;
        float alpha = alpha(app);
        for (int i = 0; i <= ci.length; i++) {
            if (i == ci.length || ci[i] < 0) {
                if (prev >= 0 || (i < ci.length)) {
                    line++;
                }
                prev = -1;
                continue;
            }
            int p = ci[i];
            if (p >= n) {
                throw new Mesher.BadIndexException("coordIndex[" + i + "] = " + p + " but there are only " + n
                        + " points");
            }
            pos[vc * 3] = (float) pts[p * 3];
            pos[vc * 3 + 1] = (float) pts[p * 3 + 1];
            pos[vc * 3 + 2] = (float) pts[p * 3 + 2];
            if (col != null) {
                int c = cpv ? (colIdx.length > 0 ? at(colIdx, i) : p) : (colIdx.length > 0 ? at(colIdx, line) : line);
                if (c < 0 || c * 3 + 2 >= cols.length) {
                    throw new Mesher.BadIndexException("color index " + c + " but there are only " + cols.length / 3
                            + " colours");
                }
                col[vc * 4] = (float) cols[c * 3];
                col[vc * 4 + 1] = (float) cols[c * 3 + 1];
                col[vc * 4 + 2] = (float) cols[c * 3 + 2];
                col[vc * 4 + 3] = alpha;
            }
            if (prev >= 0) {
                idx[ic++] = prev;
                idx[ic++] = vc;
            }
            prev = vc;
            vc++;
        }
        if (ic == 0) {
            return null;
        }
        segments += ic / 2;
        int mat = material(app, true, col != null, true, null);
        return new Primitive(PrimitiveMode.LINES, java.util.Arrays.copyOf(pos, vc * 3), null, null,
                col == null ? null : java.util.Arrays.copyOf(col, vc * 4), java.util.Arrays.copyOf(idx, ic), mat);
    }

    private static int at(int[] a, int i) throws Mesher.BadIndexException {
        if (i >= a.length) {
            throw new Mesher.BadIndexException("colorIndex has " + a.length + " entries, too few");
        }
        return a[i];
    }

    private Primitive points(VrmlNode g, VrmlNode app, Matrix4d m) {
        VrmlNode coord = g.node("coord");
        if (coord == null || coord.doubles("point").length == 0) {
            return null;
        }
        double[] pts = transformed(coord.doubles("point"), m);
        float[] pos = new float[pts.length];
        for (int i = 0; i < pts.length; i++) {
            pos[i] = (float) pts[i];
        }
        VrmlNode color = g.node("color");
        float[] col = null;
        if (color != null) {
            double[] c = color.doubles("color");
            int n = pts.length / 3;
            if (c.length / 3 >= n) {
                col = new float[n * 4];
                float alpha = alpha(app);
                for (int i = 0; i < n; i++) {
                    col[i * 4] = (float) c[i * 3];
                    col[i * 4 + 1] = (float) c[i * 3 + 1];
                    col[i * 4 + 2] = (float) c[i * 3 + 2];
                    col[i * 4 + 3] = alpha;
                }
            } else {
                warnings.add(new VrmlWarning(g.pos(), "PointSet has fewer colours than points: colours ignored"));
            }
        }
        pointCount += pos.length / 3;
        int mat = material(app, true, col != null, true, null);
        return new Primitive(PrimitiveMode.POINTS, pos, null, null, col, null, mat);
    }

    private static float alpha(VrmlNode app) {
        VrmlNode mat = app == null ? null : app.node("material");
        return mat == null ? 1f : (float) (1 - Math.max(0, Math.min(1, mat.number("transparency", 0))));
    }

    private int material(VrmlNode app, boolean doubleSided, boolean vertexColors, boolean unlitLines, Texture tex) {
        MaterialKey key = new MaterialKey(app, doubleSided, vertexColors, unlitLines);
        Integer idx = materials.get(key);
        if (idx != null) {
            return idx;
        }
        VrmlNode mat = app == null ? null : app.node("material");
        float[] base;
        float[] emissive = null;
        float roughness = 0.8f;
        if (mat == null) {
            base = new float[] {1, 1, 1, 1}; // VRML: no Material means unlit white
        } else {
            double[] d = mat.vec("diffuseColor", 0.8, 0.8, 0.8);
            double[] e = mat.vec("emissiveColor", 0, 0, 0);
            boolean hasEmissive = e[0] > 0 || e[1] > 0 || e[2] > 0;
            if (unlitLines && hasEmissive) {
                d = e; // lines and points are lit by their emissive colour only
            }
            base = new float[] {(float) d[0], (float) d[1], (float) d[2], alpha(app)};
            if (hasEmissive) {
                emissive = new float[] {(float) e[0], (float) e[1], (float) e[2]};
            }
            roughness = (float) Math.max(0.05, Math.min(1, 1 - mat.number("shininess", 0.2)));
        }
        if (vertexColors || tex != null) {
            base[0] = 1;
            base[1] = 1;
            base[2] = 1; // colours and RGB textures replace the diffuse colour
        }
        String name = mat != null && mat.defName() != null ? mat.defName()
                : app != null && app.defName() != null ? app.defName() : null;
        Material m = new Material(name, base, 0, roughness, base[3] < 1 ? AlphaMode.BLEND : AlphaMode.OPAQUE, 0.5f,
                doubleSided, tex, emissive);
        if (tex != null && texHasAlpha(tex) && m.alphaMode() == AlphaMode.OPAQUE) {
            m = new Material(name, base, 0, roughness, AlphaMode.BLEND, 0.5f, doubleSided, tex, emissive);
        }
        idx = gltf.addMaterial(m);
        materials.put(key, idx);
        return idx;
    }

    private static boolean texHasAlpha(Texture t) {
        byte[] b = t.image();
        // PNG colour types 4 and 6 carry alpha (IHDR byte 25)
        return "image/png".equals(t.mimeType()) && b.length > 25 && (b[25] == 4 || b[25] == 6);
    }

    private Texture texture(VrmlNode app) throws IOException {
        VrmlNode tn = app == null ? null : app.node("texture");
        if (tn == null) {
            return null;
        }
        Texture cached = textures.get(tn);
        if (cached != null || textures.containsKey(tn)) {
            return cached;
        }
        Texture t = switch (tn.typeName()) {
            case "ImageTexture" -> imageTexture(tn);
            case "PixelTexture" -> pixelTexture(tn);
            default -> {
                warnOnce("tex:" + tn.typeName(), tn.pos(), tn.typeName() + " is not converted");
                yield null;
            }
        };
        textures.put(tn, t);
        return t;
    }

    private Texture imageTexture(VrmlNode tn) throws IOException {
        Path base = tn.pos().file() == null ? Path.of(".") : tn.pos().file().toAbsolutePath().getParent();
        boolean rs = tn.bool("repeatS", true);
        boolean rt = tn.bool("repeatT", true);
        for (String url : tn.strings("url")) {
            String u = url.trim();
            if (u.matches("(?i)(https?|ftp|urn):.*")) {
                continue;
            }
            if (u.startsWith("file:")) {
                u = u.substring(5).replaceFirst("^//(localhost)?", "");
            }
            Path p = base.resolve(u).normalize();
            if (!Files.isRegularFile(p)) {
                continue;
            }
            byte[] bytes = Files.readAllBytes(p);
            String mime = Texture.sniffMimeType(bytes);
            if (mime == null) {
                BufferedImage img = ImageIO.read(p.toFile());
                if (img == null) {
                    warnings.add(new VrmlWarning(tn.pos(), "ImageTexture " + url + ": unreadable image format"));
                    return null;
                }
                bytes = png(img);
                mime = "image/png";
            }
            return new Texture(bytes, mime, rs, rt, null);
        }
        warnings.add(new VrmlWarning(tn.pos(), "ImageTexture: none of " + tn.strings("url")
                + " is a readable local file; drawn untextured"));
        return null;
    }

    private Texture pixelTexture(VrmlNode tn) throws IOException {
        Object v = tn.get("image");
        if (!(v instanceof int[] im) || im[0] == 0 || im[1] == 0 || im[2] == 0) {
            return null;
        }
        int w = im[0];
        int h = im[1];
        int comps = im[2];
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_ARGB);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int p = im[3 + y * w + x];
                int r;
                int g;
                int b;
                int a = 255;
                switch (comps) {
                    case 1 -> r = g = b = p & 0xff;
                    case 2 -> {
                        r = g = b = (p >> 8) & 0xff;
                        a = p & 0xff;
                    }
                    case 3 -> {
                        r = (p >> 16) & 0xff;
                        g = (p >> 8) & 0xff;
                        b = p & 0xff;
                    }
                    default -> {
                        r = (p >>> 24) & 0xff;
                        g = (p >> 16) & 0xff;
                        b = (p >> 8) & 0xff;
                        a = p & 0xff;
                    }
                }
                img.setRGB(x, h - 1 - y, (a << 24) | (r << 16) | (g << 8) | b); // VRML's first row is the bottom
            }
        }
        return new Texture(png(img), "image/png", tn.bool("repeatS", true), tn.bool("repeatT", true), null);
    }

    private static byte[] png(BufferedImage img) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }
}
