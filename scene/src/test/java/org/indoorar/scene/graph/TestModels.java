package org.indoorar.scene.graph;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Node;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;

/** Known geometry written as real .glb files with the project's glTF writer. */
public final class TestModels {

    /** The origin of {@link #room}: at world coordinates of 5,000,000 m. */
    public static final Origin ROOM_ORIGIN = new Origin(300_010.0, 5_000_020.0, 20.0, "EPSG:32188");
    /** Site-local x (glTF) of the wall plane W-1: world E = 300,015.25. */
    public static final float WALL_X = 5.25f;

    private TestModels() {
    }

    /** A quad given by four corners (x, y, z each), counter-clockwise seen from the front. */
    static Primitive quad(float[] c, float[] normal, int material) {
        float[] nrm = new float[12];
        for (int i = 0; i < 4; i++) {
            System.arraycopy(normal, 0, nrm, i * 3, 3);
        }
        return Primitive.triangles(c, nrm, new int[] {0, 1, 2, 0, 2, 3}, material);
    }

    /**
     * A room at {@link #ROOM_ORIGIN}: "Room-1" holding a red wall "W-1" (the plane x = 5.25,
     * y in [0, 3], z in [-4, 4], facing -x), a green floor "F-1" (y = 0, x in [0, 5.25],
     * z in [-4, 4], facing up) and, when {@code withBlue}, a blue wall "W-2" at z = -4 facing +z.
     */
    public static Path room(Path dir, boolean withBlue) throws IOException {
        GltfBuilder b = new GltfBuilder().origin(ROOM_ORIGIN);
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0).withDoubleSided(true));
        int green = b.addMaterial(Material.opaque("green", 0, 1, 0).withDoubleSided(true));
        int blue = b.addMaterial(Material.opaque("blue", 0, 0, 1).withDoubleSided(true));
        float x = WALL_X;
        int wallMesh = b.addMesh(Mesh.of("wall", quad(new float[] {x, 0, 4, x, 0, -4, x, 3, -4, x, 3, 4},
                new float[] {-1, 0, 0}, red)));
        int floorMesh = b.addMesh(Mesh.of("floor", quad(new float[] {0, 0, 4, x, 0, 4, x, 0, -4, 0, 0, -4},
                new float[] {0, 1, 0}, green)));
        int w = b.addNode(Node.ofMesh("W-1", wallMesh));
        int f = b.addNode(Node.ofMesh("F-1", floorMesh));
        List<Integer> kids = new java.util.ArrayList<>(List.of(w, f));
        if (withBlue) {
            int blueMesh = b.addMesh(Mesh.of("back", quad(new float[] {0, 0, -4, x, 0, -4, x, 3, -4, 0, 3, -4},
                    new float[] {0, 0, 1}, blue)));
            kids.add(b.addNode(Node.ofMesh("W-2", blueMesh)));
        }
        b.addNode(Node.group("Room-1", kids));
        Path file = dir.resolve(withBlue ? "room3.glb" : "room.glb");
        b.write(file);
        return file;
    }
}
