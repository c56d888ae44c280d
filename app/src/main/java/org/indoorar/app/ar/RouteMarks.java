package org.indoorar.app.ar;

import com.jme3.asset.AssetManager;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.shape.Sphere;
import java.util.List;
import java.util.Objects;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.aug.ArrowControl;
import org.indoorar.scene.aug.Marks;
import org.indoorar.scene.aug.Shapes3D;

/**
 * The route and the measurement points in a campus scene's augmentation (the thesis's Case
 * Study 1): the route as a thick green line a little above the floor, the animated 3D arrow ahead
 * of and below the user pointing toward the route's next point, and the measured points as red
 * spheres. In the augmentation branch, so AR mode draws them over the video and the model.
 *
 * <p>Render thread only, like the scene it draws in.
 */
public final class RouteMarks {

    /** How far above the route's points (the floor) the path line runs, metres. */
    public static final float PATH_LIFT = 0.15f;
    /** The path line's width, metres. */
    public static final float PATH_WIDTH = 0.12f;
    /** The route's colour (the map's green). */
    public static final ColorRGBA ROUTE_COLOUR = new ColorRGBA(0.1f, 0.75f, 0.25f, 1f);
    /** Radius of a measured point's sphere, metres. */
    public static final float POINT_RADIUS = 0.05f;

    /** The arrow sits this far ahead of the user and below the eye, metres. */
    public static final float ARROW_AHEAD = 1.5f;
    public static final float ARROW_BELOW = 0.4f;

    private final CampusScene scene;
    private final Camera user;
    private final AssetManager assets;
    private final Node route = new Node("route");
    private final Node points = new Node("measure-points");
    private Node arrow;
    private Vec3 arrowTarget;

    /** @param user the camera whose location is the user (the VR camera, or the AR camera following the tracker) */
    public RouteMarks(CampusScene scene, Camera user, AssetManager assets) {
        this.scene = Objects.requireNonNull(scene, "scene");
        this.user = Objects.requireNonNull(user, "user");
        this.assets = Objects.requireNonNull(assets, "assets");
        scene.graph().addAugmentation(route);
        scene.graph().addAugmentation(points);
    }

    private Marks marks() {
        return new Marks(assets, scene.site());
    }

    /** Draws a route (world points, E N H, on the floor) as the path line; null or fewer than 2 points clears it and the arrow. */
    public void setRoute(List<Vec3> world) {
        route.detachAllChildren();
        arrow = null;
        arrowTarget = null;
        if (world == null || world.size() < 2) {
            return;
        }
        List<Vec3> lifted = world.stream().map(p -> new Vec3(p.x(), p.y(), p.z() + PATH_LIFT)).toList();
        Spatial path = marks().path(lifted, PATH_WIDTH, ROUTE_COLOUR);
        route.attachChild(path);
        scene.graph().addAugmentation(route);
        setNext(world.get(1));
    }

    /**
     * Aims the arrow at the route's next point (world; the arrow turns toward it at its own
     * height, so it points along the floor). Nothing when there is no route.
     */
    public void setNext(Vec3 nextWorld) {
        if (route.getQuantity() == 0 || nextWorld == null) {
            return;
        }
        arrowTarget = nextWorld;
        if (arrow == null) {
            arrow = Shapes3D.arrow("route-arrow", 0.5f, 0.04f, 0.35f, Shapes3D.shaded(assets, ROUTE_COLOUR));
            route.attachChild(arrow);
            scene.graph().addAugmentation(route);
        }
        while (arrow.getControl(ArrowControl.class) != null) {
            arrow.removeControl(ArrowControl.class);
        }
        Vector3f t = scene.site().worldToJme(nextWorld);
        t.y = user.getLocation().y - ARROW_BELOW; // level with the arrow: it points along the floor, toward the point
        ArrowControl level = new ArrowControl(user, List.of(t), 0f, ARROW_AHEAD, ARROW_BELOW, 0.1f, 1.5f);
        arrow.addControl(level);
        level.update(0);
    }

    /** The route's node (path line and arrow) in the augmentation. */
    public Node routeNode() {
        return route;
    }

    /** The arrow while a route is shown, else null. */
    public Node arrow() {
        return arrow;
    }

    /** The point the arrow aims at (world), or null. */
    public Vec3 arrowTarget() {
        return arrowTarget;
    }

    /** Shows measured points (world) as red spheres; an empty list removes them. */
    public void setMeasurePoints(List<Vec3> world) {
        points.detachAllChildren();
        for (int i = 0; i < world.size(); i++) {
            Geometry g = Shapes3D.geometry("measure-point:" + i, new Sphere(12, 16, POINT_RADIUS),
                    Shapes3D.shaded(assets, ColorRGBA.Red));
            g.setLocalTranslation(scene.site().worldToJme(world.get(i)));
            points.attachChild(g);
        }
        scene.graph().addAugmentation(points);
    }

    /** The measured points' node in the augmentation. */
    public Node pointsNode() {
        return points;
    }

    /** Removes everything it drew from the scene. */
    public void detach() {
        scene.graph().removeAugmentation(route);
        scene.graph().removeAugmentation(points);
    }
}
