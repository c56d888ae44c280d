package org.indoorar.gis.map;

/** How the map is turned. */
public enum MapOrientation {
    /** Allocentric: north is up, the user's arrow turns. */
    NORTH_UP,
    /** Egocentric: the map turns so that the user's heading is up (the thesis's review prefers it for AR). */
    HEADING_UP
}
