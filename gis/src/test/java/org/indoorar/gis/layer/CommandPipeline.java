package org.indoorar.gis.layer;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.extrude.Campus;
import org.indoorar.gis.extrude.CampusGlb;
import org.indoorar.gis.extrude.ExtrudedBuilding;
import org.indoorar.gis.extrude.Extruder;
import org.indoorar.gis.map.MapRenderer;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapScenes;
import org.indoorar.gis.map.MapView;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.Site;
import org.indoorar.gis.model.SiteLoader;

/**
 * What {@code gis info}, {@code gis extrude} and {@code gis map} do with layers once they are
 * read, without the files they write: the summary, the site, the extruded meshes in a glTF asset
 * (the .glb writer's checks included) and a small map.
 */
final class CommandPipeline {

    private CommandPipeline() {
    }

    /** Runs everything on the layers; returns the number of buildings extruded. */
    static int run(List<FeatureLayer> layers) {
        for (FeatureLayer l : layers) {
            LayerSummary.describe(l, Crs.MTM8);
        }
        Site site = SiteLoader.of(layers, Crs.MTM8, BuildingOptions.DEFAULTS);
        List<ExtrudedBuilding> extruded = new ArrayList<>();
        for (Building b : site.buildings()) {
            extruded.add(Extruder.extrude(b));
        }
        Campus campus = new Campus(Crs.MTM8, extruded, site.blocks(), site.points());
        CampusGlb.build(campus, CampusGlb.siteOrigin(campus));
        MapScene scene = MapScenes.campus(site);
        if (!scene.bounds().isNull()) {
            MapRenderer.renderImage(scene, MapView.fit(scene.bounds(), 64, 48, 4));
        }
        return extruded.size();
    }
}
