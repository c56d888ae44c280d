package org.indoorar.scene.graph;

import com.jme3.asset.AssetKey;
import com.jme3.asset.AssetManager;
import com.jme3.light.Light;
import com.jme3.light.LightList;
import com.jme3.material.Material;
import com.jme3.material.MaterialDef;
import com.jme3.material.TechniqueDef;
import com.jme3.material.logic.TechniqueDefLogic;
import com.jme3.renderer.Caps;
import com.jme3.renderer.RenderManager;
import com.jme3.scene.Geometry;
import com.jme3.shader.DefineList;
import com.jme3.shader.Shader;
import com.jme3.shader.VarType;
import java.util.EnumSet;

/**
 * The material of lit surfaces that give off light: jME's Phong lighting with the emitted colour
 * added ({@code IndoorAR/MatDefs/EmissiveLighting.j3md}), so a VRML exit sign ({@code diffuseColor
 * 0 0 0 emissiveColor 1 0 0}, a glTF emissiveFactor [1, 0, 0] on black) is drawn red under any
 * lights or none, and a lit colour with an emissive one is brighter by it.
 *
 * <p>jME lights a Phong material in one pass per light, the passes added up by blending; the
 * emitted colour must be added once in all. {@link Logic} wraps jME's multi-pass logic and tells
 * the shader, before the passes, which share of the emitted colour each pass adds (1 / number of
 * passes), so the sum is the emitted colour whatever the number of lights.
 */
final class EmissiveLighting {

    /** The material definition's asset path. */
    static final String DEFINITION = "IndoorAR/MatDefs/EmissiveLighting.j3md";

    /** The shader's uniform of the share of the emitted colour one pass adds. */
    static final String SHARE = "g_EmissiveShare";

    private EmissiveLighting() {
    }

    /** A new material of the definition (loaded through {@code assets}, its passes wrapped once). */
    static Material create(AssetManager assets) {
        MaterialDef def = assets.loadAsset(new AssetKey<MaterialDef>(DEFINITION));
        synchronized (def) {
            for (TechniqueDef t : def.getTechniqueDefs(TechniqueDef.DEFAULT_TECHNIQUE_NAME)) {
                if (!(t.getLogic() instanceof Logic)) {
                    t.setLogic(new Logic(t.getLogic()));
                }
            }
        }
        return new Material(def);
    }

    /** jME's multi-pass lighting, with the share of the emitted colour set for its passes. */
    static final class Logic implements TechniqueDefLogic {
        private final TechniqueDefLogic passes;

        Logic(TechniqueDefLogic passes) {
            this.passes = passes;
        }

        @Override
        public Shader makeCurrent(AssetManager assetManager, RenderManager renderManager, EnumSet<Caps> rendererCaps,
                                  LightList lights, DefineList defines) {
            return passes.makeCurrent(assetManager, renderManager, rendererCaps, lights, defines);
        }

        @Override
        public void render(RenderManager renderManager, Shader shader, Geometry geometry, LightList lights,
                           Material.BindUnits lastBindUnits) {
            // jME draws one pass per light that is not ambient (or a probe), and one when there is none
            int passCount = 0;
            for (Light l : lights) {
                if (l.getType() != Light.Type.Ambient && l.getType() != Light.Type.Probe) {
                    passCount++;
                }
            }
            shader.getUniform(SHARE).setValue(VarType.Float, 1f / Math.max(1, passCount));
            passes.render(renderManager, shader, geometry, lights, lastBindUnits);
        }
    }
}
