/**
 * The glTF 2.0 document, typed: {@link org.indoorar.gltf.model.Gltf} and its records (one per kind
 * of glTF object), the checks a document read from a file passes before anything uses it
 * ({@link org.indoorar.gltf.model.GltfChecks}) and the iterative walk of its node hierarchy
 * ({@link org.indoorar.gltf.model.NodeWalk}).
 */
package org.indoorar.gltf.model;
