package org.indoorar.tracking.engine;

/** Where the tracker stands after a frame. */
public enum TrackingState {
    /** No pose yet since the start. */
    SEARCHING,
    /** Markers seen in this frame: the pose is current. */
    TRACKING,
    /** No marker in this frame, for less than the lost time: the last pose is held. */
    HOLDING,
    /** No marker for the lost time or longer: the last pose is still held, but it is stale. */
    LOST
}
