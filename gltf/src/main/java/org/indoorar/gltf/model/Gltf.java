package org.indoorar.gltf.model;

import java.util.List;

/**
 * A glTF 2.0 document, typed: what the JSON chunk of a .glb says, as IndoorAR reads and writes it.
 * Objects refer to each other by index into these lists, as in the file. A document read from a
 * file has been checked ({@link GltfChecks}): every index is in range, the nodes form a forest no
 * deeper than {@link org.indoorar.gltf.GltfLimits#MAX_NODE_DEPTH}, every accessor lies inside its
 * buffer view and every view inside its buffer.
 *
 * <p>Properties the project does not use are not kept (animations and skins are only counted, so a
 * reader can refuse them); unknown extensions are skipped.
 *
 * @param asset              the asset
 * @param extensionsUsed     names of the extensions used
 * @param extensionsRequired names of the extensions a reader must understand
 * @param scene              the default scene's index, or -1 when the file names none
 * @param scenes             the scenes
 * @param nodes              the nodes
 * @param meshes             the meshes
 * @param materials          the materials
 * @param textures           the textures
 * @param images             the images
 * @param samplers           the samplers
 * @param accessors          the accessors
 * @param bufferViews        the buffer views
 * @param buffers            the buffers
 * @param cameras            the cameras
 * @param lights             the KHR_lights_punctual lights
 * @param skins              how many skins (not read)
 * @param animations         how many animations (not read)
 */
public record Gltf(GltfAsset asset, List<String> extensionsUsed, List<String> extensionsRequired, int scene,
                   List<GltfScene> scenes, List<GltfNode> nodes, List<GltfMesh> meshes, List<GltfMaterial> materials,
                   List<GltfTexture> textures, List<GltfImage> images, List<GltfSampler> samplers,
                   List<GltfAccessor> accessors, List<GltfBufferView> bufferViews, List<GltfBuffer> buffers,
                   List<GltfCamera> cameras, List<GltfLight> lights, int skins, int animations) {

    public Gltf {
        extensionsUsed = List.copyOf(extensionsUsed);
        extensionsRequired = List.copyOf(extensionsRequired);
        scenes = List.copyOf(scenes);
        nodes = List.copyOf(nodes);
        meshes = List.copyOf(meshes);
        materials = List.copyOf(materials);
        textures = List.copyOf(textures);
        images = List.copyOf(images);
        samplers = List.copyOf(samplers);
        accessors = List.copyOf(accessors);
        bufferViews = List.copyOf(bufferViews);
        buffers = List.copyOf(buffers);
        cameras = List.copyOf(cameras);
        lights = List.copyOf(lights);
    }

    /**
     * The root nodes to draw: those of the default scene (scene 0 when the file names none), or,
     * when there is no scene at all, every node that is nobody's child.
     */
    public List<Integer> rootNodes() {
        if (!scenes.isEmpty()) {
            return scenes.get(scene >= 0 ? scene : 0).nodes();
        }
        boolean[] child = new boolean[nodes.size()];
        for (GltfNode n : nodes) {
            for (int c : n.children()) {
                if (c >= 0 && c < child.length) {
                    child[c] = true;
                }
            }
        }
        List<Integer> roots = new java.util.ArrayList<>();
        for (int i = 0; i < child.length; i++) {
            if (!child[i]) {
                roots.add(i);
            }
        }
        return roots;
    }

    /** The material of a primitive's index, glTF's default material for -1. */
    public GltfMaterial material(int index) {
        return index < 0 ? GltfMaterial.DEFAULT : materials.get(index);
    }
}
