package org.indoorar.scene.aug;

import com.jme3.asset.AssetManager;
import com.jme3.material.Material;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.shape.Box;
import com.jme3.scene.shape.Cylinder;
import com.jme3.scene.shape.Sphere;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.pick.PickResult;

/**
 * Defect marks and paths created at picked points: a sphere, a cylinder or a cube standing on the
 * picked surface (along its normal), a 3D line between two picked points, and a path as a thick
 * coloured line. Points come as world coordinates (double) and are placed through the
 * {@link JmeSiteFrame}; sizes are metres.
 */
public final class Marks {

    /** User-data key of the kind of mark ("sphere", "cylinder", "cube", "line", "path"). */
    public static final String KIND = "indoorar:mark";

    private final AssetManager assets;
    private final JmeSiteFrame site;

    public Marks(AssetManager assets, JmeSiteFrame site) {
        this.assets = assets;
        this.site = site;
    }

    private Material material(ColorRGBA c) {
        return Shapes3D.shaded(assets, c);
    }

    /** A sphere of {@code radius} centred on the picked point. */
    public Spatial sphere(PickResult at, float radius, ColorRGBA color) {
        Geometry g = Shapes3D.geometry("mark-sphere", new Sphere(16, 24, radius), material(color));
        g.setLocalTranslation(site.worldToJme(at.world()));
        return tag(g, "sphere", at);
    }

    /** A cylinder of {@code radius} and {@code height} standing on the picked surface along its normal. */
    public Spatial cylinder(PickResult at, float radius, float height, ColorRGBA color) {
        Geometry g = Shapes3D.geometry("mark-cylinder", new Cylinder(2, 24, radius, height, true), material(color));
        return standOn(g, at, height, "cylinder");
    }

    /** A cube of side {@code size} standing on the picked surface, a face on it. */
    public Spatial cube(PickResult at, float size, ColorRGBA color) {
        Geometry g = Shapes3D.geometry("mark-cube", new Box(size / 2, size / 2, size / 2), material(color));
        return standOn(g, at, size, "cube");
    }

    /** A 3D line of {@code width} between two world points (E, N, H metres). */
    public Spatial line(Vec3 fromWorld, Vec3 toWorld, float width, ColorRGBA color) {
        Geometry g = Shapes3D.geometry("mark-line",
                Tubes.polyline(List.of(site.worldToJme(fromWorld), site.worldToJme(toWorld)), width), material(color));
        g.setUserData(KIND, "line");
        return g;
    }

    /** A path through world points (E, N, H metres) as a thick coloured line. */
    public Spatial path(List<Vec3> world, float width, ColorRGBA color) {
        Geometry g = Shapes3D.geometry("path", Tubes.polyline(world.stream().map(site::worldToJme).toList(), width),
                Shapes3D.flat(assets, color));
        g.setUserData(KIND, "path");
        return g;
    }

    /** The path's points in jME site coordinates (for an {@link ArrowControl}). */
    public List<Vector3f> jmePoints(List<Vec3> world) {
        return world.stream().map(site::worldToJme).toList();
    }

    /** Puts a shape centred on its local z axis (height {@code h}) on the picked surface. */
    private Spatial standOn(Geometry g, PickResult at, float h, String kind) {
        Vector3f n = JmeSiteFrame.worldDirectionToJme(at.normal()).normalizeLocal();
        Quaternion rot = new Quaternion();
        Vector3f up = Math.abs(n.y) > 0.99f ? Vector3f.UNIT_X : Vector3f.UNIT_Y;
        rot.lookAt(n, up); // local +z along the normal
        g.setLocalRotation(rot);
        Node holder = new Node("mark-" + kind);
        holder.attachChild(g);
        g.setLocalTranslation(n.mult(h / 2));
        holder.setLocalTranslation(site.worldToJme(at.world()));
        return tag(holder, kind, at);
    }

    private static Spatial tag(Spatial s, String kind, PickResult at) {
        s.setUserData(KIND, kind);
        if (at.elementId() != null) {
            s.setUserData("indoorar:onElement", at.elementId());
        }
        return s;
    }
}
