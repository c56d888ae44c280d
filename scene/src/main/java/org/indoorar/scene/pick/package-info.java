/**
 * Picking: a screen point becomes a ray from the viewpoint, the closest hit gives the element id,
 * the world point (double) and the surface normal ({@link org.indoorar.scene.pick.Picker}); and the
 * automatic picking of the thesis's Figure 3.5 ({@link org.indoorar.scene.pick.AutoPickState}).
 */
package org.indoorar.scene.pick;
