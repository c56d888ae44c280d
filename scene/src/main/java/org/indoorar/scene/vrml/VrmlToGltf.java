package org.indoorar.scene.vrml;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.SiteFrame;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Origin;
import org.indoorar.scene.vrml.WalkedScene.LightUse;
import org.indoorar.scene.vrml.WalkedScene.ViewpointUse;
import org.indoorar.scene.vrml.parse.NodeBudget;
import org.indoorar.scene.vrml.parse.VrmlParser;
import org.indoorar.scene.vrml.parse.VrmlScene;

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
 * translation computed in double precision, minus the origin). Colours, normals, texture
 * coordinates, ccw, solid and creaseAngle belong to the mesh. Two exceptions: a use under a mirroring transform refers to a mirrored copy of the mesh (shared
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
 * <p>Frames: the VRML model frame is y-up like glTF, x east and z south, so the model point
 * (x, y, z) is the world point (E, N, H) = (x, -z, y); the origin o (a model point) is the site
 * frame's origin (E0, N0, H0) = (ox, -oz, oy), written as {@link Origin}, and a glTF point is the
 * model point in that site frame ({@link ModelFrame}, {@link org.indoorar.common.geom.SiteFrame}).
 *
 * <p>Materials map to metallic-roughness PBR: diffuseColor to base colour, transparency to alpha
 * (BLEND), emissiveColor to the emissive factor, shininess to roughness = 1 - shininess, solid
 * FALSE to doubleSided. Colours are written unchanged but for components outside 0..1, which are
 * clamped. Textures (ImageTexture, PixelTexture) are embedded (GIF and other formats re-encoded
 * as PNG); TextureTransform is baked into the texture coordinates.
 *
 * <p>Files: Inline and ImageTexture URLs are read only under the scene's folder or an allowed root
 * ({@link ConvertOptions#allowedRoots()}); others are refused with a warning, unopened. Limits:
 * {@link VrmlLimits}; past one, a {@link VrmlException} at the node.
 *
 * <p>Not thread-safe: one converter per conversion.
 */
public final class VrmlToGltf {

    /** Near clipping plane of a Viewpoint's camera (metres) when no NavigationInfo gives an avatarSize. */
    public static final double DEFAULT_ZNEAR = 0.1;

    /** VRML's default Viewpoint.fieldOfView (radians). */
    static final double DEFAULT_FIELD_OF_VIEW = 0.785398;

    /** Key of the glTF node extra holding a VRML Text (see {@link TextLabels}). */
    public static final String TEXT_EXTRA = "indoorar:text";

    private final ConvertOptions options;
    private final Warnings warnings = new Warnings();
    private ConversionReport report;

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
        NodeBudget budget = new NodeBudget(options.limits());
        VrmlScene scene = VrmlParser.parse(in, budget);
        VrmlToGltf c = new VrmlToGltf(options);
        GltfBuilder b = c.build(scene, budget);
        b.assetExtra("indoorar:source", in.getFileName().toString());
        b.write(out);
        return c.report;
    }

    /** Builds the glTF of a parsed scene without writing it. */
    public static GltfBuilder toGltf(VrmlScene scene, ConvertOptions options, List<VrmlWarning> warningsOut)
            throws IOException, VrmlException {
        VrmlToGltf c = new VrmlToGltf(options);
        GltfBuilder b = c.build(scene, new NodeBudget(options.limits()));
        warningsOut.addAll(c.warnings.list());
        return b;
    }

    private GltfBuilder build(VrmlScene scene, NodeBudget budget) throws IOException, VrmlException {
        warnings.addAll(scene.warnings());
        LocalFiles files = new LocalFiles(scene.file(), options.allowedRoots());
        // pass 1: the tree of named groups and every use of a Shape, a light and a Viewpoint
        WalkedScene walked = SceneWalker.walk(scene, options, warnings, files, budget);
        SiteFrame site = ModelFrame.siteFrameAt(OriginChoice.choose(options, walked.shapes()));
        GltfBuilder gltf = new GltfBuilder().generator("IndoorAR VRML97 converter")
                .origin(Origin.of(site, options.crs()));
        // pass 2: meshes, lights and cameras on that tree
        ShapeWriter shapes = new ShapeWriter(gltf, site, warnings, files, options.limits());
        shapes.writeAll(walked.shapes());
        for (LightUse l : walked.lights()) {
            Lights.write(l, gltf, site, warnings);
        }
        for (ViewpointUse v : walked.viewpoints()) {
            Cameras.write(v, walked.navigationInfo(), gltf, site, warnings);
        }
        List<Integer> roots = new ArrayList<>();
        List<String> named = new ArrayList<>();
        for (TreeNode c : walked.root().children) {
            roots.add(c.emit(gltf, named));
        }
        gltf.addScene(scene.file() == null ? "scene" : scene.file().getFileName().toString(), roots);
        report = new ConversionReport(shapes.triangles, shapes.segments, shapes.points, walked.shapes().size(),
                List.copyOf(named), ModelFrame.modelOrigin(site), warnings.list(), shapes.texts);
        return gltf;
    }
}
