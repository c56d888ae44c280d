package org.indoorar.scene.graph;

import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.scene.Spatial;

/**
 * A viewpoint stored in a model: a glTF camera (a VRML Viewpoint once converted). Like a glTF
 * camera it looks down its Spatial's local -Z with local +Y up, so once the model is placed in the
 * scene the Spatial's world transform is the camera pose in jME coordinates.
 *
 * @param name  the node's name (the Viewpoint's DEF name or description)
 * @param node  the Spatial carrying the camera (inside the loaded model)
 * @param yfov  the vertical field of view in radians, NaN when the camera is orthographic
 */
public record ModelViewpoint(String name, Spatial node, float yfov) {

    /** Where the viewpoint is, in jME coordinates of the scene (call after the scene's geometric update). */
    public Vector3f location() {
        return node.getWorldTranslation().clone();
    }

    /** The viewpoint's orientation in jME coordinates (a jME camera with it looks down the same axis). */
    public Quaternion rotation() {
        // A jME camera looks down its local +Z; a glTF camera down -Z: turn half about Y.
        return node.getWorldRotation().mult(new Quaternion().fromAngleAxis((float) Math.PI, Vector3f.UNIT_Y));
    }
}
