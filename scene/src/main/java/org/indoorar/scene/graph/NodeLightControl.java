package org.indoorar.scene.graph;

import com.jme3.light.DirectionalLight;
import com.jme3.light.Light;
import com.jme3.light.PointLight;
import com.jme3.light.SpotLight;
import com.jme3.math.Vector3f;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.scene.control.AbstractControl;

/**
 * Keeps a model's light where its glTF node is: jME lights live in world coordinates, so a light
 * of a model placed in the site frame follows the node's world transform (position for point and
 * spot lights, the node's -Z for directional and spot lights, as KHR_lights_punctual defines).
 */
public final class NodeLightControl extends AbstractControl {

    private final Light light;

    public NodeLightControl(Light light) {
        this.light = light;
    }

    /** The light this control moves. */
    public Light light() {
        return light;
    }

    @Override
    protected void controlUpdate(float tpf) {
        sync();
    }

    /** Moves the light to the node's current world transform (also done every update). */
    public void sync() {
        if (spatial == null) {
            return;
        }
        Vector3f at = spatial.getWorldTranslation();
        Vector3f dir = spatial.getWorldRotation().mult(Vector3f.UNIT_Z.negate());
        if (light instanceof PointLight p) {
            p.setPosition(at);
        } else if (light instanceof SpotLight s) {
            s.setPosition(at);
            s.setDirection(dir);
        } else if (light instanceof DirectionalLight d) {
            d.setDirection(dir);
        }
    }

    @Override
    protected void controlRender(RenderManager rm, ViewPort vp) {
        // After the geometric update, before the queue is drawn: the light is where the node is now.
        sync();
    }
}
