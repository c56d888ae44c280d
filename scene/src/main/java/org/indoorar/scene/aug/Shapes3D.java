package org.indoorar.scene.aug;

import com.jme3.asset.AssetManager;
import com.jme3.material.Material;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.math.ColorRGBA;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Node;
import com.jme3.scene.shape.Cylinder;

/** Meshes and materials shared by the augmentations. Sizes in metres. */
public final class Shapes3D {

    private Shapes3D() {
    }

    /** A flat (unlit) material of a colour; blended when the colour's alpha is below 1. */
    public static Material flat(AssetManager assets, ColorRGBA color) {
        Material m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
        m.setColor("Color", color.clone());
        if (color.a < 1) {
            m.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
        }
        return m;
    }

    /** A lit (Phong) material of a colour, so 3D shapes show their form. */
    public static Material shaded(AssetManager assets, ColorRGBA color) {
        Material m = new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
        m.setBoolean("UseMaterialColors", true);
        m.setColor("Diffuse", color.clone());
        m.setColor("Ambient", color.clone());
        m.setColor("Specular", ColorRGBA.White.mult(0.2f));
        m.setFloat("Shininess", 16f);
        if (color.a < 1) {
            m.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
        }
        return m;
    }

    /** A geometry with a material, in the transparent bucket when the material blends. */
    public static Geometry geometry(String name, Mesh mesh, Material m) {
        Geometry g = new Geometry(name, mesh);
        g.setMaterial(m);
        if (m.getAdditionalRenderState().getBlendMode() != BlendMode.Off) {
            g.setQueueBucket(Bucket.Transparent);
        }
        return g;
    }

    /**
     * A 3D arrow of {@code length} along local +z from its origin: a cylinder shaft and a cone
     * head (the last {@code headFraction} of the length).
     */
    public static Node arrow(String name, float length, float radius, float headFraction, Material m) {
        float headLen = length * headFraction;
        float shaftLen = length - headLen;
        Geometry shaft = geometry(name + "-shaft", new Cylinder(2, 16, radius, shaftLen, true), m);
        shaft.setLocalTranslation(0, 0, shaftLen / 2);
        Geometry head = geometry(name + "-head", new Cylinder(2, 16, radius * 2.2f, 0.0001f, headLen, true, false), m);
        head.setLocalTranslation(0, 0, shaftLen + headLen / 2);
        Node n = new Node(name);
        n.attachChild(shaft);
        n.attachChild(head);
        return n;
    }
}
