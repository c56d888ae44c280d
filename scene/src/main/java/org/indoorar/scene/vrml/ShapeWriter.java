package org.indoorar.scene.vrml;

import java.io.IOException;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.SiteFrame;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Primitive;
import org.indoorar.gltf.PrimitiveMode;
import org.indoorar.gltf.Texture;
import org.indoorar.scene.vrml.WalkedScene.ShapeUse;
import org.indoorar.scene.vrml.geometry.FaceSet;
import org.indoorar.scene.vrml.geometry.Grids;
import org.indoorar.scene.vrml.geometry.MeshData;
import org.indoorar.scene.vrml.geometry.Mesher;
import org.indoorar.scene.vrml.geometry.Shapes;
import org.indoorar.scene.vrml.geometry.TexCoords;
import org.indoorar.scene.vrml.geometry.Transforms;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Matrix3d;
import org.joml.Matrix4d;
import org.joml.Vector3d;

/**
 * Pass 2 for the Shapes: each use of a Shape becomes a mesh node. Geometry drawn once is baked
 * (its points transformed to the model frame in double precision, minus the origin, then rounded
 * to floats); geometry drawn more than once is one mesh in its own frame that every use's node
 * refers to, with the use's transform on the node (see {@link VrmlToGltf}).
 */
final class ShapeWriter {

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
     * Where a primitive's positions go. Baked geometry: each point p is the model point {@code m p}
     * in the site frame ({@code site} set). Shared geometry, in its own frame: {@code m p - anchor},
     * the anchor chosen from the geometry itself when its coordinates are first transformed.
     */
    private static final class Frame {
        final Matrix4d m;
        final SiteFrame site;
        double[] anchor;

        private Frame(Matrix4d m, SiteFrame site) {
            this.m = m;
            this.site = site;
        }

        static Frame baked(Matrix4d m, SiteFrame site) {
            return new Frame(m, site);
        }

        static Frame meshOwn(Matrix4d m) {
            return new Frame(m, null);
        }
    }

    private final GltfBuilder gltf;
    private final SiteFrame site;
    private final Warnings warnings;
    private final Materials materials;
    private final Textures textures;
    private final VrmlLimits limits;
    /** Vertices of the meshes written so far (a shared mesh once). */
    private long vertices;
    private final Map<ShareKey, Integer> shareableUses = new HashMap<>();
    private final Map<ShareKey, SharedMesh> sharedMeshes = new HashMap<>();
    long triangles;
    long segments;
    long points;
    int texts;

    ShapeWriter(GltfBuilder gltf, SiteFrame site, Warnings warnings, LocalFiles files, VrmlLimits limits) {
        this.gltf = gltf;
        this.site = site;
        this.warnings = warnings;
        this.limits = limits;
        this.materials = new Materials(gltf, warnings);
        this.textures = new Textures(warnings, files, limits);
    }

    /** Writes every use, sharing a mesh between the uses that can share one. */
    void writeAll(List<ShapeUse> uses) throws IOException, VrmlException {
        for (ShapeUse s : uses) {
            ShareKey k = shareKey(s);
            if (k != null) {
                shareableUses.merge(k, 1, Integer::sum);
            }
        }
        for (ShapeUse s : uses) {
            write(s);
        }
    }

    /**
     * The key under which a use of a Shape can share its mesh with other uses, or null when it
     * cannot: no geometry, or a transform glTF's translation-rotation-scale cannot express
     * (shear from a non-uniform scale under a rotation, or a zero scale).
     */
    private static ShareKey shareKey(ShapeUse su) {
        VrmlNode geom = su.shape().node("geometry");
        if (geom == null || Transforms.decompose(su.m()) == null) {
            return null;
        }
        return new ShareKey(geom, su.shape().node("appearance"), su.m().determinant3x3() < 0);
    }

    private void write(ShapeUse su) throws IOException, VrmlException {
        VrmlNode shape = su.shape();
        VrmlNode geom = shape.node("geometry");
        if (geom == null) {
            return;
        }
        VrmlNode app = shape.node("appearance");
        String name = shape.defName() != null ? shape.defName() : geom.defName();
        if (geom.typeName().equals("Text")) {
            if (TextLabels.write(su, geom, app, name, site, warnings)) {
                texts++;
            }
            return;
        }
        ShareKey key = shareKey(su);
        if (key != null && shareableUses.getOrDefault(key, 0) > 1) {
            sharedUse(su, key, name);
            return;
        }
        Primitive prim = primitive(geom, app, Frame.baked(su.m(), site));
        if (prim == null) {
            return;
        }
        spend(prim, geom);
        count(prim);
        TreeNode t = new TreeNode(name, shape.pos());
        t.mesh = gltf.addMesh(Mesh.of(name, prim));
        su.parent().children.add(t);
    }

    /**
     * One use of geometry that is used more than once: the mesh is made at the first use, in the
     * geometry's own frame (mirrored in x for mirrored uses, so that every node's transform keeps
     * its handedness), and each use is a node that carries the use's transform and refers to it.
     */
    private void sharedUse(ShapeUse su, ShareKey key, String name) throws IOException, VrmlException {
        SharedMesh sm = sharedMeshes.get(key);
        if (sm == null) {
            if (sharedMeshes.containsKey(key)) {
                return; // the geometry draws nothing
            }
            Matrix4d f = key.mirrored() ? new Matrix4d().scaling(-1, 1, 1) : new Matrix4d();
            Frame frame = Frame.meshOwn(f);
            Primitive prim = primitive(key.geometry(), key.appearance(), frame);
            if (prim != null) {
                spend(prim, key.geometry());
            }
            sm = prim == null ? null : new SharedMesh(gltf.addMesh(Mesh.of(name, prim)), prim, frame.anchor);
            sharedMeshes.put(key, sm);
            if (sm == null) {
                return;
            }
        }
        count(sm.primitive());
        // the mesh point v is the model point F^-1 (v + anchor), F the mesh frame's mirror (its own inverse)
        Matrix4d m = new Matrix4d(su.m());
        if (key.mirrored()) {
            m.scale(-1, 1, 1);
        }
        double[][] rs = Transforms.decompose(m);
        double[] a = sm.anchor();
        Vector3d t = m.transformPosition(new Vector3d(a[0], a[1], a[2]));
        TreeNode node = new TreeNode(name, su.shape().pos());
        node.mesh = sm.mesh();
        node.translation = ModelFrame.toGltf(site, t);
        node.rotationAndScale(rs);
        su.parent().children.add(node);
    }

    /** Counts a new mesh's vertices; fails past {@link VrmlLimits#maxVertices()}. */
    private void spend(Primitive prim, VrmlNode geom) throws VrmlException {
        vertices += prim.vertexCount();
        if (vertices > limits.maxVertices()) {
            throw new VrmlException(geom.pos().file(), geom.pos().line(), geom.pos().column(), geom.typeName()
                    + ": the .glb would hold more than " + VrmlLimits.count(limits.maxVertices())
                    + " vertices, the limit of one conversion");
        }
    }

    private void count(Primitive prim) {
        switch (prim.mode()) {
            case TRIANGLES -> triangles += prim.elementCount();
            case LINES -> segments += prim.elementCount();
            case POINTS -> points += prim.elementCount();
        }
    }

    /** The primitive of one geometry node, its positions placed by {@code frame}; null when it draws nothing. */
    private Primitive primitive(VrmlNode geom, VrmlNode app, Frame frame) throws IOException, VrmlException {
        try {
            return switch (geom.typeName()) {
                case "IndexedFaceSet", "Box", "Sphere", "Cylinder", "Cone", "ElevationGrid", "Extrusion" ->
                        faces(geom, app, frame);
                case "IndexedLineSet" -> {
                    VrmlNode coord = geom.node("coord");
                    yield coord == null ? null
                            : LineSets.lines(geom, app, transformed(coord.doubles("point"), frame), materials);
                }
                case "PointSet" -> {
                    VrmlNode coord = geom.node("coord");
                    yield coord == null || coord.doubles("point").length == 0 ? null
                            : LineSets.points(geom, app, transformed(coord.doubles("point"), frame), materials, warnings);
                }
                default -> {
                    warnings.once("geom:" + geom.typeName(), geom.pos(), geom.typeName() + " is not a geometry node");
                    yield null;
                }
            };
        } catch (Mesher.BadIndexException | IllegalArgumentException e) {
            throw new VrmlException(geom.pos().file(), geom.pos().line(), geom.pos().column(), geom.typeName() + ": "
                    + e.getMessage());
        }
    }

    /**
     * Coordinates of a geometry node transformed by the frame's matrix, then either put in the
     * site frame (baked), or made relative to the mesh's anchor: the floor of the coordinates'
     * minimum corner when they lie beyond {@link ConvertOptions#AUTO_ORIGIN_LIMIT}, else zero.
     */
    private static double[] transformed(double[] local, Frame frame) {
        double[] out = new double[local.length];
        Vector3d v = new Vector3d();
        for (int i = 0; i + 2 < local.length; i += 3) {
            frame.m.transformPosition(v.set(local[i], local[i + 1], local[i + 2]));
            if (frame.site != null) {
                ModelFrame.toGltf(frame.site, v.x, v.y, v.z, out, i);
            } else {
                out[i] = v.x;
                out[i + 1] = v.y;
                out[i + 2] = v.z;
            }
        }
        if (frame.site != null) {
            return out;
        }
        if (frame.anchor == null) {
            frame.anchor = anchor(out);
        }
        double[] o = frame.anchor;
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
            case "ElevationGrid" -> local = Grids.elevationGrid(g, limits.maxVertices());
            case "Extrusion" -> local = Grids.extrusion(g, limits.maxVertices());
            default -> local = indexedFaceSet(g);
        }
        if (local == null || local.coordIndex().length == 0) {
            return null;
        }
        Texture tex = textures.texture(app);
        double[] tc = local.texcoords();
        FaceSet.Binding texBind = local.texBind();
        if (tex != null && tc == null) {
            tc = TexCoords.defaultTexCoords(local.coords());
            texBind = FaceSet.Binding.BY_COORD;
        }
        if (tex == null) {
            tc = null;
        } else {
            tc = TexCoords.textureTransform(tc, app.node("textureTransform"));
        }
        boolean flip = m.determinant() < 0;
        FaceSet fs = new FaceSet(transformed(local.coords(), frame), local.coordIndex(),
                transformedNormals(local.normals(), m), local.normalBind(), local.colors(), local.colorBind(), tc, texBind,
                local.ccw() != flip, local.convex(), local.creaseAngle());
        float alpha = Materials.alpha(app);
        MeshData md = Mesher.mesh(fs, alpha);
        if (md.indices().length == 0) {
            return null;
        }
        int mat = materials.material(app, !solid, md.colors() != null, false, tex);
        return new Primitive(PrimitiveMode.TRIANGLES, md.positions(), md.normals(), md.texcoords(), md.colors(),
                md.indices(), mat);
    }

    private FaceSet indexedFaceSet(VrmlNode g) {
        VrmlNode coord = g.node("coord");
        if (coord == null) {
            warnings.once("ifs-no-coord", g.pos(), "IndexedFaceSet without coord: nothing to draw");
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
}
