package org.indoorar.scene.graph;

import com.jme3.bounding.BoundingBox;
import com.jme3.math.Vector3f;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.VertexBuffer.Type;
import java.nio.FloatBuffer;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.Texture.TextureTransform;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfPrimitive;

/**
 * glTF mesh primitives as jME Geometries: one jME {@link Mesh} per primitive however many nodes
 * draw it (a glTF mesh used by several nodes stays shared), with its material from
 * {@link GlbMaterials}.
 */
final class GlbMeshes {

    private final Path file;
    private final Gltf g;
    private final GlbBuffers buffers;
    private final GlbMaterials materials;
    private final Map<Long, Mesh> cache = new HashMap<>();
    private long triangles;

    GlbMeshes(Path file, Gltf gltf, GlbBuffers buffers, GlbMaterials materials) {
        this.file = file;
        this.g = gltf;
        this.buffers = buffers;
        this.materials = materials;
    }

    /** Triangles of the Geometries made so far (a mesh drawn twice counts twice). */
    long triangles() {
        return triangles;
    }

    /** A Geometry of primitive {@code prim} of mesh {@code mesh}, named {@code name}. */
    Geometry geometry(int mesh, int prim, String name) {
        GltfPrimitive p = g.meshes().get(mesh).primitives().get(prim);
        long key = ((long) mesh << 20) | prim;
        Mesh m = cache.get(key);
        if (m == null) {
            m = mesh(mesh, prim, p);
            cache.put(key, m);
        }
        triangles += m.getTriangleCount();
        Geometry geom = new Geometry(name, m);
        boolean lit = p.mode() >= 4 && !materials.unlit(p.material());
        boolean vertexColors = m.getBuffer(Type.Color) != null;
        geom.setMaterial(materials.material(p.material(), lit, vertexColors));
        if (materials.blended(p.material())) {
            geom.setQueueBucket(Bucket.Transparent);
        }
        return geom;
    }

    private Mesh mesh(int meshIndex, int prim, GltfPrimitive p) {
        String what = "meshes[" + meshIndex + "].primitives[" + prim + "]";
        Mesh m = new Mesh();
        m.setMode(switch (p.mode()) {
            case 0 -> Mesh.Mode.Points;
            case 1 -> Mesh.Mode.Lines;
            case 2 -> Mesh.Mode.LineLoop;
            case 3 -> Mesh.Mode.LineStrip;
            case 4 -> Mesh.Mode.Triangles;
            case 5 -> Mesh.Mode.TriangleStrip;
            default -> Mesh.Mode.TriangleFan; // 6: the checks allow 0 .. 6
        });
        int pa = p.attribute("POSITION");
        FloatBuffer pos = buffers.floats(pa, "VEC3", 3, what + " POSITION");
        int vertices = pos.limit() / 3;
        m.setBuffer(Type.Position, 3, pos);
        if (p.attribute("NORMAL") >= 0) {
            m.setBuffer(Type.Normal, 3, buffers.floats(sameCount(p, "NORMAL", vertices, what), "VEC3", 3,
                    what + " NORMAL"));
        }
        if (p.attribute("TEXCOORD_0") >= 0) {
            FloatBuffer uv = buffers.floats(sameCount(p, "TEXCOORD_0", vertices, what), "VEC2", 2, what + " TEXCOORD_0");
            TextureTransform tt = materials.textureTransform(p.material());
            if (tt != null) {
                GlbMaterials.transformUv(uv, tt);
            }
            m.setBuffer(Type.TexCoord, 2, uv);
        }
        if (p.attribute("COLOR_0") >= 0) {
            m.setBuffer(Type.Color, 4, buffers.colors(sameCount(p, "COLOR_0", vertices, what), what + " COLOR_0"));
        }
        if (p.indices() >= 0) {
            buffers.setIndices(m, p.indices(), vertices, what + " indices");
        }
        m.updateCounts();
        GltfAccessor a = g.accessors().get(pa);
        if (a.min() != null && a.max() != null) {
            // glTF requires POSITION's min and max: the bound without a pass over the vertices.
            double[] l = a.min();
            double[] h = a.max();
            m.setBound(new BoundingBox(new Vector3f((float) l[0], (float) l[1], (float) l[2]),
                    new Vector3f((float) h[0], (float) h[1], (float) h[2])));
        } else {
            m.updateBound();
        }
        m.setStatic();
        return m;
    }

    /** The accessor of an attribute that must have one value per vertex. */
    private int sameCount(GltfPrimitive p, String attribute, int vertices, String what) {
        int i = p.attribute(attribute);
        int count = g.accessors().get(i).count();
        if (count != vertices) {
            throw GltfException.inJson(file, p.at().line(), p.at().column(), what + " " + attribute + ": " + count
                    + " values for " + vertices + " vertices");
        }
        return i;
    }
}
