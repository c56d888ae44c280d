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
 * @param floorHeight metres per storey for {@code levelsAttribute}, &gt; 0
 * @param defaultHeight metres when no attribute gives the height, &gt; 0
 * @param defaultBase metres when no attribute gives the base level
 * @param idAttributes attributes tried in order for the id that links to the facility database
 * @param nameAttribute attribute holding the display name
 */
public record BuildingOptions(String heightAttribute, String baseAttribute, String levelsAttribute,
                              double floorHeight, double defaultHeight, double defaultBase,
                              List<String> idAttributes, String nameAttribute) {

    public static final BuildingOptions DEFAULTS = new BuildingOptions("height", "min_height", "building:levels",
            3.5, 10.0, 0.0, List.of("id", "key"), "name");

    public BuildingOptions {
        if (!(floorHeight > 0) || !(defaultHeight > 0) || !Double.isFinite(defaultBase)) {
            throw new IllegalArgumentException("floor height and default height must be > 0 and the default base finite, got "
                    + floorHeight + ", " + defaultHeight + ", " + defaultBase);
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
