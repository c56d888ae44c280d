package org.indoorar.scene.graph;

import com.jme3.asset.AssetManager;
import com.jme3.material.MatParam;
import com.jme3.material.MatParamTexture;
import com.jme3.material.Material;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.material.RenderState.FaceCullMode;
import com.jme3.math.ColorRGBA;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.VertexBuffer;
import java.util.Map;
import java.util.WeakHashMap;

/**
 * Applies a {@link DisplayStyle} to every Geometry of a branch, always starting from the
 * authored material and mesh (remembered the first time a Geometry is seen), so styles can be
 * changed back and forth without drift.
 *
 * <p>Not thread-safe: call on the render thread when the branch is attached.
 */
public final class BranchStyler {

    private record Authored(Material material, Mesh mesh, Bucket bucket) {
    }

    private final AssetManager assets;
    private final Map<Geometry, Authored> authored = new WeakHashMap<>();

    public BranchStyler(AssetManager assets) {
        this.assets = assets;
    }

    /** Restyles every Geometry under {@code branch}. */
    public void apply(Node branch, DisplayStyle style) {
        branch.setCullHint(style.invisible() ? Spatial.CullHint.Always : Spatial.CullHint.Inherit);
        branch.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                style(g, style);
            }
        });
    }

    /** Forgets what was authored for the Geometries under {@code branch} (after replacing them for good). */
    public void forget(Spatial branch) {
        branch.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                authored.remove(g);
            }
        });
    }

    private void style(Geometry g, DisplayStyle style) {
        if (style.equals(DisplayStyle.DEFAULT) && !authored.containsKey(g)) {
            return; // never restyled: it is as authored already (no material copies for big models)
        }
        Authored a = authored.computeIfAbsent(g, k -> new Authored(k.getMaterial(), k.getMesh(), k.getQueueBucket()));
        Mesh mesh = a.mesh();
        boolean points = style.mode() == DisplayMode.POINT_CLOUD;
        if (points && mesh.getMode() != Mesh.Mode.Points) {
            mesh = mesh.clone(); // shallow: shares the vertex buffers
            mesh.setMode(Mesh.Mode.Points);
            mesh.clearBuffer(VertexBuffer.Type.Index);
            mesh.updateCounts();
        }
        g.setMesh(mesh);
        Material m = (style.lit() && !points) ? a.material().clone() : unlit(a.material(), a.mesh(), style);
        if (style.mode() == DisplayMode.WIREFRAME) {
            m.getAdditionalRenderState().setWireframe(true);
            m.getAdditionalRenderState().setFaceCullMode(FaceCullMode.Off);
        }
        double keep = 1 - style.transparency();
        if (keep < 1) {
            scaleAlpha(m, (float) keep);
            m.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
            m.getAdditionalRenderState().setDepthWrite(false);
            g.setQueueBucket(Bucket.Transparent);
        } else {
            g.setQueueBucket(a.bucket());
        }
        g.setMaterial(m);
    }

    private Material unlit(Material authoredMat, Mesh mesh, DisplayStyle style) {
        Material m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
        m.setColor("Color", flatColor(authoredMat));
        MatParam tex = firstParam(authoredMat, "BaseColorMap", "DiffuseMap", "ColorMap");
        if (tex instanceof MatParamTexture t && t.getTextureValue() != null) {
            m.setTexture("ColorMap", t.getTextureValue());
        }
        if (mesh.getBuffer(VertexBuffer.Type.Color) != null) {
            m.setBoolean("VertexColor", true);
        }
        if (style.mode() == DisplayMode.POINT_CLOUD) {
            m.setFloat("PointSize", style.pointSize());
        }
        m.getAdditionalRenderState().setBlendMode(authoredMat.getAdditionalRenderState().getBlendMode());
        m.getAdditionalRenderState().setFaceCullMode(authoredMat.getAdditionalRenderState().getFaceCullMode());
        return m;
    }

    /**
     * The flat colour of an unlit style: the base colour, brightened by what the material emits (a
     * self-lit exit sign of black diffuse and red emission stays red with the lights off).
     */
    private static ColorRGBA flatColor(Material m) {
        ColorRGBA c = baseColor(m);
        MatParam e = m.getParam("Emissive");
        if (e != null && e.getValue() instanceof ColorRGBA emitted) {
            c.set(Math.min(1, c.r + emitted.r), Math.min(1, c.g + emitted.g), Math.min(1, c.b + emitted.b), c.a);
        }
        return c;
    }

    /** The authored base colour (PBR BaseColor, Phong Diffuse or unshaded Color), white when none. */
    public static ColorRGBA baseColor(Material m) {
        MatParam p = firstParam(m, "BaseColor", "Diffuse", "Color");
        return p != null && p.getValue() instanceof ColorRGBA c ? c.clone() : ColorRGBA.White.clone();
    }

    private static MatParam firstParam(Material m, String... names) {
        for (String n : names) {
            MatParam p = m.getParam(n);
            if (p != null) {
                return p;
            }
        }
        return null;
    }

    private static void scaleAlpha(Material m, float keep) {
        boolean any = false;
        for (String n : new String[] {"BaseColor", "Diffuse", "Color"}) {
            if (m.getMaterialDef().getMaterialParam(n) != null) {
                MatParam p = m.getParam(n);
                ColorRGBA c = p != null && p.getValue() instanceof ColorRGBA v ? v.clone() : ColorRGBA.White.clone();
                c.a *= keep;
                m.setColor(n, c);
                any = true;
                if (n.equals("Diffuse") && m.getMaterialDef().getMaterialParam("UseMaterialColors") != null) {
                    m.setBoolean("UseMaterialColors", true);
                }
            }
        }
        if (!any) {
            throw new IllegalStateException("material " + m.getMaterialDef().getName() + " has no colour to make transparent");
        }
    }
}
