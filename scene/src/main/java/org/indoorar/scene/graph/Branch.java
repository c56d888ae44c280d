package org.indoorar.scene.graph;

/** The two branches of the thesis's scene graph. */
public enum Branch {
    /** The virtual model: interiors, ducts, extruded buildings. */
    MODEL,
    /** The augmentation: captions, arrows, paths, defect marks; shown even when the model is hidden. */
    AUGMENTATION
}
