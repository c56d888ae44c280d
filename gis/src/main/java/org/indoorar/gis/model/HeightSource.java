package org.indoorar.gis.model;

/** Where a building's height (or base level) came from. */
public enum HeightSource {
    /** The height (base) attribute named in the {@link BuildingOptions}. */
    ATTRIBUTE,
    /** The levels attribute times the floor height. */
    LEVELS,
    /** No usable attribute: the default of the {@link BuildingOptions}. */
    DEFAULT
}
