/**
 * Placing a CAD model in the world (thesis Sections 3.2.1, 4.5.4(a)): from two diagonal points
 * known in the model's frame and in the world, the rotation about the vertical, the uniform scale
 * and the translation; stored beside the model. World coordinates are doubles (E, N, H, metres).
 */
package org.indoorar.scene.place;
