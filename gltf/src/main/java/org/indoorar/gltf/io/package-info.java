/**
 * Reading and writing .glb files: the one reader of the container ({@link org.indoorar.gltf.io.Glb},
 * on {@link org.indoorar.gltf.io.GlbContainer}), and the JSON chunk's reader and writer on
 * Jackson's streaming API ({@link org.indoorar.gltf.io.GltfJsonReader},
 * {@link org.indoorar.gltf.io.GltfJsonWriter}).
 */
package org.indoorar.gltf.io;
