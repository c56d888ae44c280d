package org.indoorar.gis.extrude;

import java.util.List;
import org.indoorar.gis.model.Building;

/**
 * A building extruded from its footprint: walls, roof and floor, which together close the volume
 * (every edge shared by exactly two triangles; normals outward).
 *
 * @param building the building it was made from
 * @param walls the facades, one quad per footprint edge, holes' walls facing into the courtyards
 * @param roof the roof at {@link Building#roofLevel()}, normals up
 * @param floor the floor at {@link Building#baseLevel()}, normals down
 */
public record ExtrudedBuilding(Building building, WorldMesh walls, WorldMesh roof, WorldMesh floor) {

    /** The three parts, walls first. */
    public List<WorldMesh> parts() {
        return List.of(walls, roof, floor);
    }

    public int triangleCount() {
        return walls.triangleCount() + roof.triangleCount() + floor.triangleCount();
    }
}
