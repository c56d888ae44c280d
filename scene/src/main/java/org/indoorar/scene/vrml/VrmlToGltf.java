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
import org.indoorar.gltf.Camera;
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
 * <p>Geometry drawn once is baked: every vertex is transformed to the model frame in double
 * precision, the origin is subtracted, and only then is it rounded to a float, so a model in world
 * coordinates keeps millimetres. The glTF keeps the VRML hierarchy of DEF-named grouping nodes
 * (their names are the element ids), each with an identity transform; unnamed groups are merged
 * into their parent. Each use of a Shape becomes a mesh node (named by the Shape's or its
 * geometry's DEF name when there is one).
 *
 * <p>DEF/USE is shared, not copied: geometry drawn more than once (the same geometry node with the
 * same appearance node, which a USE'd Shape, a Shape inside a USE'd group, or a USE'd geometry
 * under the same appearance gives) becomes one glTF mesh in the geometry's own frame, and each
 * use's node carries that use's whole transform as translation, rotation and scale (the
 * translation computed in double precision, minus the origin). Colours, normals, texture coordinates, ccw, solid and creaseAngle belong to the mesh.
 * Two exceptions: a use under a mirroring transform refers to a mirrored copy of the mesh (shared
 * by all mirrored uses), so that every node keeps a positive determinant; a use whose transform
 * glTF cannot express (shear, from a non-uniform scale above a rotation, or a zero scale) is
 * baked. Geometry whose own coordinates lie beyond {@link ConvertOptions#AUTO_ORIGIN_LIMIT} is
 * stored relative to the floor of its minimum corner, which the nodes' translations add back.
 *
 * <p>Each Viewpoint becomes a perspective glTF camera on its own node, named by the Viewpoint's
 * DEF name or else its description. Both look down their local -z with +y up, so the node's
 * rotation is the Viewpoint's orientation in the model frame. VRML's fieldOfView is the smaller
 * of the view's two angles; it is written as the vertical angle {@code yfov} with no aspect ratio,
 * which is the same view on a landscape viewport (width at least the height; on a portrait one
 * the horizontal angle would be the smaller). The near plane is half the bound NavigationInfo's
 * avatarSize[0] (VRML's recommendation), the far plane its visibilityLimit (none when 0), both
 * scaled by the Viewpoint's transform as VRML says; without an avatarSize the near plane is
 * {@link #DEFAULT_ZNEAR}. The node keeps {@code extras."indoorar:viewpoint"} (description,
 * fieldOfView, jump).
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

    /** Near clipping plane of a Viewpoint's camera (metres) when no NavigationInfo gives an avatarSize. */
    public static final double DEFAULT_ZNEAR = 0.1;

    /** VRML's default Viewpoint.fieldOfView (radians). */
    static final double DEFAULT_FIELD_OF_VIEW = 0.785398;

    /** Largest cosine between two axes of a transform still taken as perpendicular (no shear). */
    private static final double SHEAR_TOLERANCE = 1e-6;

    private final ConvertOptions options;
    private final List<VrmlWarning> warnings = new ArrayList<>();
    private final Map<Path, VrmlScene> inlineCache = new HashMap<>();
    private final Deque<Path> inlineStack = new ArrayDeque<>();
    private final List<ShapeInstance> shapes = new ArrayList<>();
    private final List<LightInstance> lights = new ArrayList<>();
    private final List<ViewpointInstance> viewpoints = new ArrayList<>();
    private final Map<ShareKey, Integer> shareableUses = new HashMap<>();
    private final Map<ShareKey, SharedMesh> sharedMeshes = new HashMap<>();
    private VrmlNode navigationInfo;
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
    private int texts;
    private final List<String> named = new ArrayList<>();

    /** A glTF node being assembled. */
    private static final class TNode {
        final String name;
        final List<TNode> children = new ArrayList<>();
        int mesh = -1;
        int light = -1;
        int camera = -1;
        double[] translation;
        double[] rotation;
        double[] scale;
        Map<String, Object> extras;

        TNode(String name) {
            this.name = name;
        }
    }

    private record ShapeInstance(VrmlNode shape, Matrix4d m, TNode parent) {
    }

    /**
     * What makes two uses of geometry drawable by one glTF mesh: the same geometry node, the same
     * appearance node (materials and textures belong to the mesh's primitives) and the same
     * handedness of the use's transform (a mirrored use draws the mirror image of the mesh).
     */
    private record ShareKey(VrmlNode geometry, VrmlNode appearance, boolean mirrored) {
    }

    /**
     * A mesh written once for several uses.
     *
     * @param mesh      the glTF mesh index
     * @param primitive its primitive (for the counts)
     * @param anchor    the mesh-frame point its positions are relative to (zero unless the geometry's
     *                  own coordinates are too far out for floats)
     */
    private record SharedMesh(int mesh, Primitive primitive, double[] anchor) {
    }

    /**
     * Where a primitive's positions go: each point p becomes {@code m p - sub}. With {@code rebase},
     * {@code sub} is chosen from the geometry itself when its coordinates are first transformed.
     */
    private static final class Frame {
        final Matrix4d m;
        double[] sub;
        final boolean rebase;

        Frame(Matrix4d m, double[] sub, boolean rebase) {
            this.m = m;
            this.sub = sub;
            this.rebase = rebase;
        }
    }

    private record ViewpointInstance(VrmlNode viewpoint, Matrix4d m, TNode node) {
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
                new double[] {ox, oy, oz}, List.copyOf(warnings), texts);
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
            ShareKey k = shareKey(s);
            if (k != null) {
                shareableUses.merge(k, 1, Integer::sum);
            }
        }
        for (ShapeInstance s : shapes) {
            shape(s);
        }
        for (LightInstance l : lights) {
            light(l);
        }
        for (ViewpointInstance v : viewpoints) {
            camera(v);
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
        Node n = new Node(t.name, kids, t.translation, t.rotation, t.scale, t.mesh, t.light, t.camera, t.extras);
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
            case "NavigationInfo" -> {
                // VRML binds the first NavigationInfo of the main file; those of Inlines are not bound
                if (navigationInfo == null && inlineStack.size() <= 1) {
                    navigationInfo = n;
                }
                warnOnce(n.typeName(), n.pos(), "NavigationInfo: only avatarSize and visibilityLimit are kept (the "
                        + "cameras' clipping planes)");
            }
            case "Background", "Fog", "Sound", "AudioClip", "Text", "FontStyle", "MovieTexture" ->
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

    /** A Viewpoint's node is placed now (keeping its order among its siblings); its camera is made in pass 2. */
    private void viewpoint(VrmlNode n, Matrix4d m, TNode parent) {
        String description = n.string("description", "");
        TNode v = new TNode(n.defName() != null ? n.defName() : description.isBlank() ? null : description);
        viewpoints.add(new ViewpointInstance(n, new Matrix4d(m), v));
        parent.children.add(v);
    }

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

    /** A Viewpoint's camera and its node's place (see the class comment). */
    private void camera(ViewpointInstance vi) {
        VrmlNode n = vi.viewpoint();
        Matrix4d m = vi.m();
        double[] p = n.vec("position", 0, 0, 10);
        Vector3d pos = m.transformPosition(new Vector3d(p[0], p[1], p[2]));
        Quaterniond q = new Quaterniond();
        m.getNormalizedRotation(q);
        q.mul(axisAngle(n.vec("orientation", 0, 0, 1, 0))).normalize();
        double fov = n.number("fieldOfView", DEFAULT_FIELD_OF_VIEW);
        if (!(fov > 0 && fov < Math.PI)) {
            warnings.add(new VrmlWarning(n.pos(), "Viewpoint.fieldOfView " + fov + " is not in (0, pi): "
                    + DEFAULT_FIELD_OF_VIEW + " is used"));
            fov = DEFAULT_FIELD_OF_VIEW;
        }
        double scale = Math.cbrt(Math.abs(m.determinant3x3()));
        if (!(scale > 0 && Double.isFinite(scale))) {
            scale = 1;
        }
        double znear = DEFAULT_ZNEAR;
        double zfar = 0;
        if (navigationInfo != null) {
            double[] avatar = navigationInfo.doubles("avatarSize");
            if (avatar.length > 0 && avatar[0] > 0) {
                znear = avatar[0] / 2 * scale;
            }
            double visibility = navigationInfo.number("visibilityLimit", 0);
            if (visibility > 0) {
                zfar = visibility * scale;
                if ((float) zfar <= (float) znear) {
                    warnings.add(new VrmlWarning(navigationInfo.pos(), "NavigationInfo.visibilityLimit " + visibility
                            + " is not beyond the near plane " + znear + ": the cameras have no far plane"));
                    zfar = 0;
                }
            }
        }
        TNode t = vi.node();
        t.camera = gltf.addCamera(new Camera(t.name, (float) fov, (float) znear, (float) zfar, 0));
        t.translation = new double[] {pos.x - ox, pos.y - oy, pos.z - oz};
        if (q.x != 0 || q.y != 0 || q.z != 0) {
            t.rotation = new double[] {q.x, q.y, q.z, q.w};
        }
        Map<String, Object> vp = new LinkedHashMap<>();
        vp.put("description", n.string("description", ""));
        vp.put("fieldOfView", n.number("fieldOfView", DEFAULT_FIELD_OF_VIEW));
        vp.put("jump", n.bool("jump", true));
        t.extras = Map.of("indoorar:viewpoint", vp);
    }

    /**
     * The key under which a use of a Shape can share its mesh with other uses, or null when it
     * cannot: no geometry, or a transform glTF's translation-rotation-scale cannot express
     * (shear from a non-uniform scale under a rotation, or a zero scale).
     */
    private static ShareKey shareKey(ShapeInstance si) {
        VrmlNode geom = si.shape().node("geometry");
        if (geom == null || decompose(si.m()) == null) {
            return null;
        }
        return new ShareKey(geom, si.shape().node("appearance"), si.m().determinant3x3() < 0);
    }

    /**
     * Splits the linear part of {@code m} into a rotation and a scale per axis, R S:
     * {@code {{qx, qy, qz, qw}, {sx, sy, sz}}} (sx negative when the determinant is), or null when
     * it has shear or a zero scale.
     */
    static double[][] decompose(Matrix4d m) {
        Vector3d[] c = {new Vector3d(m.m00(), m.m01(), m.m02()), new Vector3d(m.m10(), m.m11(), m.m12()),
                new Vector3d(m.m20(), m.m21(), m.m22())};
        double[] s = new double[3];
        for (int k = 0; k < 3; k++) {
            s[k] = c[k].length();
            if (!(s[k] > 1e-12) || !Double.isFinite(s[k])) {
                return null;
            }
            c[k].div(s[k]);
            if (Math.abs(s[k] - 1) < 1e-12) {
                s[k] = 1;
            }
        }
        for (int a = 0; a < 3; a++) {
            for (int b = a + 1; b < 3; b++) {
                if (Math.abs(c[a].dot(c[b])) > SHEAR_TOLERANCE) {
                    return null;
                }
            }
        }
        if (c[0].dot(new Vector3d(c[1]).cross(c[2])) < 0) {
            c[0].negate();
            s[0] = -s[0];
        }
        Quaterniond q = new Quaterniond().setFromNormalized(new Matrix3d(c[0].x, c[0].y, c[0].z, c[1].x, c[1].y,
                c[1].z, c[2].x, c[2].y, c[2].z)).normalize();
        return new double[][] {{q.x, q.y, q.z, q.w}, s};
    }

    private void shape(ShapeInstance si) throws IOException, VrmlException {
        VrmlNode shape = si.shape();
        VrmlNode geom = shape.node("geometry");
        if (geom == null) {
            return;
        }
        VrmlNode app = shape.node("appearance");
        String name = shape.defName() != null ? shape.defName() : geom.defName();
        if (geom.typeName().equals("Text")) {
            text(si, geom, app, name);
            return;
        }
        ShareKey key = shareKey(si);
        if (key != null && shareableUses.getOrDefault(key, 0) > 1) {
            sharedUse(si, key, name);
            return;
        }
        Primitive prim = primitive(geom, app, new Frame(si.m(), new double[] {ox, oy, oz}, false));
        if (prim == null) {
            return;
        }
        count(prim);
        TNode t = new TNode(name);
        t.mesh = gltf.addMesh(Mesh.of(name, prim));
        si.parent().children.add(t);
    }

    /**
     * One use of geometry that is used more than once: the mesh is made at the first use, in the
     * geometry's own frame (mirrored in x for mirrored uses, so that every node's transform keeps
     * its handedness), and each use is a node that carries the use's transform and refers to it.
     */
    private void sharedUse(ShapeInstance si, ShareKey key, String name) throws IOException, VrmlException {
        SharedMesh sm = sharedMeshes.get(key);
        if (sm == null) {
            if (sharedMeshes.containsKey(key)) {
                return; // the geometry draws nothing
            }
            Matrix4d f = key.mirrored() ? new Matrix4d().scaling(-1, 1, 1) : new Matrix4d();
            Frame frame = new Frame(f, null, true);
            Primitive prim = primitive(key.geometry(), key.appearance(), frame);
            sm = prim == null ? null : new SharedMesh(gltf.addMesh(Mesh.of(name, prim)), prim, frame.sub);
            sharedMeshes.put(key, sm);
            if (sm == null) {
                return;
            }
        }
        count(sm.primitive());
        // the mesh point v is the model point F^-1 (v + anchor), F the mesh frame's mirror (its own inverse)
        Matrix4d m = new Matrix4d(si.m());
        if (key.mirrored()) {
            m.scale(-1, 1, 1);
        }
        double[][] rs = decompose(m);
        double[] a = sm.anchor();
        Vector3d t = m.transformPosition(new Vector3d(a[0], a[1], a[2]));
        TNode node = new TNode(name);
        node.mesh = sm.mesh();
        node.translation = new double[] {t.x - ox, t.y - oy, t.z - oz};
        if (rs[0][0] != 0 || rs[0][1] != 0 || rs[0][2] != 0) {
            node.rotation = rs[0];
        }
        if (rs[1][0] != 1 || rs[1][1] != 1 || rs[1][2] != 1) {
            node.scale = rs[1];
        }
        si.parent().children.add(node);
    }

    /** Key of the glTF node extra holding a VRML Text (see {@link #text}). */
    public static final String TEXT_EXTRA = "indoorar:text";

    /**
     * A Text geometry: glTF has no text, so the text itself is kept as the node extra
     * {@link #TEXT_EXTRA} (the lines, the font size and spacing, the justification, the family and
     * style, and the colour from the Material), on a node carrying the Shape's transform. The text
     * lies in that node's x-y plane, facing +z, the first line's baseline on y = 0, as in VRML.
     * IndoorAR's .glb reader draws it; other glTF viewers see an empty node.
     */
    private void text(ShapeInstance si, VrmlNode geom, VrmlNode app, String name) {
        List<String> lines = geom.strings("string");
        if (lines.isEmpty() || lines.stream().allMatch(String::isEmpty)) {
            return;
        }
        double[][] rs = decompose(si.m());
        if (rs == null) {
            warnings.add(new VrmlWarning(geom.pos(), "Text under a sheared or zero scale is left out"));
            return;
        }
        VrmlNode fs = geom.node("fontStyle");
        Map<String, Object> t = new LinkedHashMap<>();
        t.put("lines", List.copyOf(lines));
        t.put("size", fs == null ? 1.0 : fs.number("size", 1));
        t.put("spacing", fs == null ? 1.0 : fs.number("spacing", 1));
        List<String> justify = fs == null ? List.of() : fs.strings("justify");
        String major = justify.isEmpty() ? "BEGIN" : justify.get(0);
        t.put("justify", major.equals("FIRST") ? "BEGIN" : major);
        t.put("family", fs == null || fs.strings("family").isEmpty() ? "SERIF" : fs.strings("family").get(0));
        t.put("style", fs == null ? "PLAIN" : fs.string("style", "PLAIN"));
        t.put("leftToRight", fs == null || fs.bool("leftToRight", true));
        t.put("topToBottom", fs == null || fs.bool("topToBottom", true));
        VrmlNode mat = app == null ? null : app.node("material");
        double[] c = mat == null ? new double[] {1, 1, 1} : mat.vec("diffuseColor", 0.8, 0.8, 0.8);
        if (mat != null && mat.has("emissiveColor")) {
            double[] e = mat.vec("emissiveColor", 0, 0, 0);
            if (e[0] + e[1] + e[2] > c[0] + c[1] + c[2]) {
                c = e; // text drawn in its emissive colour, as browsers light it
            }
        }
        double alpha = mat == null ? 1 : 1 - mat.number("transparency", 0);
        t.put("color", List.of(c[0], c[1], c[2], alpha));
        if (geom.has("length") || geom.has("maxExtent")) {
            warnOnce("Text.length", geom.pos(), "Text length and maxExtent are not applied");
        }
        Vector3d p = si.m().getTranslation(new Vector3d());
        TNode node = new TNode(name);
        node.translation = new double[] {p.x - ox, p.y - oy, p.z - oz};
        if (rs[0][0] != 0 || rs[0][1] != 0 || rs[0][2] != 0) {
            node.rotation = rs[0];
        }
        if (rs[1][0] != 1 || rs[1][1] != 1 || rs[1][2] != 1) {
            node.scale = rs[1];
        }
        node.extras = Map.of(TEXT_EXTRA, t);
        texts++;
        si.parent().children.add(node);
    }

    private void count(Primitive prim) {
        switch (prim.mode()) {
            case TRIANGLES -> triangles += prim.elementCount();
            case LINES -> segments += prim.elementCount();
            case POINTS -> pointCount += prim.elementCount();
        }
    }

    /** The primitive of one geometry node, its positions placed by {@code frame}; null when it draws nothing. */
    private Primitive primitive(VrmlNode geom, VrmlNode app, Frame frame) throws IOException, VrmlException {
        try {
            return switch (geom.typeName()) {
                case "IndexedFaceSet", "Box", "Sphere", "Cylinder", "Cone", "ElevationGrid", "Extrusion" ->
                        faces(geom, app, frame);
                case "IndexedLineSet" -> lines(geom, app, frame);
                case "PointSet" -> points(geom, app, frame);
                default -> {
                    warnOnce("geom:" + geom.typeName(), geom.pos(), geom.typeName() + " is not a geometry node");
                    yield null;
                }
            };
        } catch (Mesher.BadIndexException | IllegalArgumentException e) {
            throw new VrmlException(geom.pos().file(), geom.pos().line(), geom.pos().column(), geom.typeName() + ": "
                    + e.getMessage());
        }
    }

    /**
     * Coordinates of a geometry node transformed by the frame's matrix, minus its offset (the
     * origin; or, for a rebased frame, the floor of the coordinates' minimum corner when they lie
     * beyond {@link ConvertOptions#AUTO_ORIGIN_LIMIT}, else zero).
     */
    private static double[] transformed(double[] local, Frame frame) {
        double[] out = new double[local.length];
        Vector3d v = new Vector3d();
        for (int i = 0; i + 2 < local.length; i += 3) {
            frame.m.transformPosition(v.set(local[i], local[i + 1], local[i + 2]));
            out[i] = v.x;
            out[i + 1] = v.y;
            out[i + 2] = v.z;
        }
        if (frame.sub == null) {
            frame.sub = frame.rebase ? anchor(out) : new double[3];
        }
        double[] o = frame.sub;
        for (int i = 0; i + 2 < out.length; i += 3) {
            out[i] -= o[0];
            out[i + 1] -= o[1];
            out[i + 2] -= o[2];
        }
        return out;
    }

    /** Zero, or the floor of the minimum corner when the points reach beyond the float-safe distance. */
    private static double[] anchor(double[] xyz) {
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double reach = 0;
        for (int i = 0; i + 2 < xyz.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                min[k] = Math.min(min[k], xyz[i + k]);
                reach = Math.max(reach, Math.abs(xyz[i + k]));
            }
        }
        if (reach <= ConvertOptions.AUTO_ORIGIN_LIMIT) {
            return new double[3];
        }
        return new double[] {Math.floor(min[0]), Math.floor(min[1]), Math.floor(min[2])};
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

    private Primitive faces(VrmlNode g, VrmlNode app, Frame frame) throws IOException, VrmlException,
            Mesher.BadIndexException {
        Matrix4d m = frame.m;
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
        FaceSet fs = new FaceSet(transformed(local.coords(), frame), local.coordIndex(),
                transformedNormals(local.normals(), m), local.normalBind(), local.colors(), local.colorBind(), tc, texBind,
                local.ccw() != flip, local.convex(), local.creaseAngle());
        float alpha = alpha(app);
        MeshData md = Mesher.mesh(fs, alpha);
        if (md.indices().length == 0) {
            return null;
        }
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

    private Primitive lines(VrmlNode g, VrmlNode app, Frame frame) throws Mesher.BadIndexException {
        VrmlNode coord = g.node("coord");
        if (coord == null) {
            return null;
        }
        double[] pts = transformed(coord.doubles("point"), frame);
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

    private Primitive points(VrmlNode g, VrmlNode app, Frame frame) {
        VrmlNode coord = g.node("coord");
        if (coord == null || coord.doubles("point").length == 0) {
            return null;
        }
        double[] pts = transformed(coord.doubles("point"), frame);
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
