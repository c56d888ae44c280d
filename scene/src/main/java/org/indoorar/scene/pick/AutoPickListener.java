package org.indoorar.scene.pick;

/** Receives the automatic picks, on the render thread. */
@FunctionalInterface
public interface AutoPickListener {

    /**
     * The user has been idle and the element at the centre of the view was picked.
     *
     * @param result the hit, or null when nothing is at the centre of the view
     */
    void picked(PickResult result);
}
