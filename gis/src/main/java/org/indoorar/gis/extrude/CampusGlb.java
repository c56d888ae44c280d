package org.indoorar.gis.extrude;

import org.indoorar.common.geom.Vec3;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.model.Block;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.PointObject;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Node;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;
import org.indoorar.gltf.PrimitiveMode;
import org.locationtech.jts.geom.Envelope;

/**
 * Writes a {@link Campus} as one .glb through the shared glTF writer.
 *
 * <p>glTF positions are floats, so they are written in the site frame of the design notes
 * relative to a site origin (E0, N0, H0) near the data: x = E - E0, y = z - H0, z = -(N - N0).
 * The origin is recorded in double precision as the asset's {@code indoorar:origin} extras with
 * the CRS. Scene: a root {@code campus} with groups {@code buildings} (one node per building, named
 * by its id, a mesh of walls, roof and floor primitives, extras id, name, base level, height and
 * where the height came from), {@code blocks} (ground polygons) and {@code points} (mesh-less nodes
 * at each object's place, turned by its heading, extras kind and model, for the scene to fill with
 * the named model). Texture coordinates are metres (u along, v up; glTF's v runs down).
 */
public final class CampusGlb {

    private CampusGlb() {
    }

    /** A site origin near the data: the south-west corner of the bounds rounded down to the metre, at the lowest level. */
    public static Origin siteOrigin(Campus c) {
        Envelope e = c.bounds();
        if (e.isNull()) {
            return new Origin(0, 0, 0, c.crs().code());
        }
        return new Origin(Math.floor(e.getMinX()), Math.floor(e.getMinY()), Math.floor(c.lowestLevel()), c.crs().code());
    }

    /** Builds the glTF asset (not yet written). */
    public static GltfBuilder build(Campus c, Origin o) {
        GltfBuilder b = new GltfBuilder().origin(o).generator("IndoorAR gis extrude");
        int facade = b.addMaterial(Material.opaque("facade", 0.62f, 0.55f, 0.48f));
        int roof = b.addMaterial(Material.opaque("roof", 0.35f, 0.33f, 0.32f));
        int ground = b.addMaterial(Material.opaque("ground", 0.55f, 0.65f, 0.45f));

        List<Integer> buildingNodes = new ArrayList<>();
        for (ExtrudedBuilding eb : c.buildings()) {
            List<Primitive> prims = new ArrayList<>();
            add(prims, eb.walls(), o, facade);
            add(prims, eb.roof(), o, roof);
            add(prims, eb.floor(), o, facade);
            if (prims.isEmpty()) {
                continue;
            }
            Building bd = eb.building();
            int mesh = b.addMesh(new Mesh(bd.id(), prims));
            Map<String, Object> extras = new LinkedHashMap<>();
            extras.put("id", bd.id());
            extras.put("name", bd.name());
            extras.put("baseLevel", bd.baseLevel());
            extras.put("height", bd.height());
            extras.put("heightSource", bd.heightSource().name());
            buildingNodes.add(b.addNode(new Node(bd.id(), List.of(), null, null, null, mesh, -1, extras)));
        }
        List<Integer> blockNodes = new ArrayList<>();
        for (Block bl : c.blocks()) {
            WorldMesh m = Extruder.ground(bl);
            List<Primitive> prims = new ArrayList<>();
            add(prims, m, o, ground);
            if (prims.isEmpty()) {
                continue;
            }
            int mesh = b.addMesh(new Mesh(bl.id(), prims));
            blockNodes.add(b.addNode(new Node(bl.id(), List.of(), null, null, null, mesh, -1,
                    Map.of("kind", bl.kind()))));
        }
        List<Integer> pointNodes = new ArrayList<>();
        for (PointObject p : c.points()) {
            double half = Math.toRadians(-p.headingDeg()) / 2; // about glTF +y (up): heading clockwise from north
            Node n = new Node(p.id(), List.of(),
                    o.siteFrame().worldToYUp(new Vec3(p.x(), p.y(), p.z())).toArray(),
                    new double[] {0, Math.sin(half), 0, Math.cos(half)},
                    new double[] {p.scale(), p.scale(), p.scale()}, -1, -1,
                    Map.of("kind", p.kind(), "model", p.model()));
            pointNodes.add(b.addNode(n));
        }
        List<Integer> groups = new ArrayList<>();
        groups.add(b.addNode(Node.group("buildings", buildingNodes)));
        if (!blockNodes.isEmpty()) {
            groups.add(b.addNode(Node.group("blocks", blockNodes)));
        }
        if (!pointNodes.isEmpty()) {
            groups.add(b.addNode(Node.group("points", pointNodes)));
        }
        int root = b.addNode(Node.group("campus", groups));
        b.addScene("campus", List.of(root));
        return b;
    }

    /** Builds and writes the .glb atomically. */
    public static void write(Campus c, Origin o, Path file) throws IOException {
        build(c, o).write(file);
    }

    private static void add(List<Primitive> prims, WorldMesh m, Origin o, int material) {
        if (m.isEmpty()) {
            return;
        }
        float[] uv = m.uvs().clone();
        for (int i = 1; i < uv.length; i += 2) {
            uv[i] = -uv[i];
        }
        prims.add(new Primitive(PrimitiveMode.TRIANGLES, m.siteLocalPositions(o.siteFrame()),
                m.siteLocalNormals(), uv, null, m.indices(), material));
    }
}
