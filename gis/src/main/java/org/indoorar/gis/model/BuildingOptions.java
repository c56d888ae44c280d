package org.indoorar.gis.model;

import java.util.List;

/**
 * How buildings are made from a footprint layer's attributes.
 *
 * <p>Defaults ({@link #DEFAULTS}) follow OpenStreetMap's tags: height from {@code height}, base
 * level from {@code min_height}, levels from {@code building:levels} times a floor height of
 * 3.5 m, else a default height of 10 m on a base level of 0 m; the id from {@code id}, then
 * {@code key}, then the feature id; the name from {@code name}.
 *
 * @param heightAttribute attribute holding the height above the base level, metres
 * @param baseAttribute attribute holding the base level (z of the floor), metres in the site CRS's height
 * @param levelsAttribute attribute holding the number of storeys
 * @param floorHeight metres per storey for {@code levelsAttribute}, &gt; 0 and at most {@link #MAX_FLOOR_HEIGHT}
 * @param defaultHeight metres when no attribute gives the height, &gt; 0 and at most {@link #MAX_HEIGHT}
 * @param defaultBase metres when no attribute gives the base level, at most {@link #MAX_LEVEL} from 0
 * @param idAttributes attributes tried in order for the id that links to the facility database
 * @param nameAttribute attribute holding the display name
 */
public record BuildingOptions(String heightAttribute, String baseAttribute, String levelsAttribute,
                              double floorHeight, double defaultHeight, double defaultBase,
                              List<String> idAttributes, String nameAttribute) {

    /** The greatest height accepted, metres: above any building (the tallest stands 828 m). */
    public static final double MAX_HEIGHT = 1000;
    /** The farthest a base level (or any height in the site) may be from 0, metres: beyond Everest and the Dead Sea. */
    public static final double MAX_LEVEL = 10_000;
    /** The most storeys accepted (the tallest building has 163). */
    public static final double MAX_LEVELS = 300;
    /** The greatest storey height accepted, metres. */
    public static final double MAX_FLOOR_HEIGHT = 100;

    public static final BuildingOptions DEFAULTS = new BuildingOptions("height", "min_height", "building:levels",
            3.5, 10.0, 0.0, List.of("id", "key"), "name");

    public BuildingOptions {
        if (!(floorHeight > 0 && floorHeight <= MAX_FLOOR_HEIGHT) || !(defaultHeight > 0 && defaultHeight <= MAX_HEIGHT)
                || !(Math.abs(defaultBase) <= MAX_LEVEL)) {
            throw new IllegalArgumentException("the floor height must be > 0 and <= " + (int) MAX_FLOOR_HEIGHT
                    + " m, the default height > 0 and <= " + (int) MAX_HEIGHT + " m and the default base within "
                    + (int) MAX_LEVEL + " m of 0; got " + floorHeight + ", " + defaultHeight + ", " + defaultBase);
        }
        idAttributes = List.copyOf(idAttributes);
    }

    public BuildingOptions withHeightAttribute(String a) {
        return new BuildingOptions(a, baseAttribute, levelsAttribute, floorHeight, defaultHeight, defaultBase, idAttributes, nameAttribute);
    }

    public BuildingOptions withBaseAttribute(String a) {
        return new BuildingOptions(heightAttribute, a, levelsAttribute, floorHeight, defaultHeight, defaultBase, idAttributes, nameAttribute);
    }

    public BuildingOptions withDefaultHeight(double h) {
        return new BuildingOptions(heightAttribute, baseAttribute, levelsAttribute, floorHeight, h, defaultBase, idAttributes, nameAttribute);
    }

    public BuildingOptions withLevels(String attribute, double metresPerLevel) {
        return new BuildingOptions(heightAttribute, baseAttribute, attribute, metresPerLevel, defaultHeight, defaultBase, idAttributes, nameAttribute);
    }
}
