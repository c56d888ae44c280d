/**
 * Rendering: the view state that draws the two branches (augmentation depth-tested with the model
 * or on top of it), the side-by-side stereo state, and an offscreen renderer that captures frames
 * to images (for tests and tools; runs under Xvfb with Mesa's software OpenGL).
 */
package org.indoorar.scene.render;
