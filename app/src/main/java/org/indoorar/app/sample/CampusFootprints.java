package org.indoorar.app.sample;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.Layers;
import org.indoorar.common.error.InputException;

/**
 * The sample campus's building layer, derived from OpenStreetMap footprints of Concordia's
 * downtown (Sir George Williams) campus: each building gets a short id (Concordia's building
 * code, such as {@code EV}), its name, and heights.
 *
 * <p>Heights: the OpenStreetMap data carries no heights or levels. Where the number of storeys
 * is known from the buildings' public descriptions ({@link #KNOWN_LEVELS}), the height is
 * storeys x {@link SampleCampus#STOREY_M}; elsewhere it is {@link #DEFAULT_HEIGHT_M}. Heights in
 * the layer are elevations, as the world's H is: {@code min_height} is the ground elevation
 * ({@link SampleCampus#GROUND_H}) and {@code height} the roof's elevation, so that
 * {@code gis extrude} (extruded height = height - min_height) stands the buildings on the same
 * ground as the floor model; {@code height_m} is the height above ground.
 *
 * <p>Reading a layer this class wrote gives the same layer again (the derivation is idempotent),
 * so the checked-in layer is a valid input of the generator.
 */
final class CampusFootprints {

    /** Storeys above ground where they are known (public descriptions of the buildings). */
    static final Map<String, Integer> KNOWN_LEVELS = Map.of("EV", 17, "H", 12, "MB", 15);

    /** Height above ground of a building whose storeys are not known, metres. */
    static final double DEFAULT_HEIGHT_M = 10.0;

    /** One building of the layer. */
    record Building(String id, String name, Integer levels, double heightM, Feature feature) {
    }

    private static final Pattern CODE = Pattern.compile("^([A-Z]{1,3}) - .+");
    private static final Pattern CODE_BUILDING = Pattern.compile("^([A-Z]{1,3}) Building$");
    private static final Pattern WAY = Pattern.compile("^way_([0-9]+)$");

    final List<Building> buildings;
    final FeatureLayer layer;

    private CampusFootprints(List<Building> buildings, FeatureLayer layer) {
        this.buildings = buildings;
        this.layer = layer;
    }

    /** Reads the OpenStreetMap footprints (or a layer this class wrote) and derives the campus layer. */
    static CampusFootprints read(Path file) throws IOException {
        List<FeatureLayer> layers = Layers.read(file);
        if (layers.isEmpty()) {
            throw new InputException(file, 0, 0, "no layer: the footprints must be one polygon layer");
        }
        FeatureLayer in = layers.get(0).transformedTo(Crs.MTM8);
        List<Building> out = new ArrayList<>();
        List<Feature> features = new ArrayList<>();
        int index = 0;
        for (Feature f : in.features()) {
            index++;
            String campus = f.text("campus");
            if (campus != null && !campus.equals("SGW")) {
                continue; // Loyola: not the downtown campus
            }
            String id = idOf(f, index);
            String name = nameOf(f);
            String street = f.text("street") == null ? null : f.text("street").strip();
            String number = f.text("housenumber");
            if (id.equals("EV")) {
                number = "1515"; // the carrier file has 1151; the building is at 1515 Ste-Catherine St. W.
            }
            Integer levels = KNOWN_LEVELS.get(id);
            double height = levels == null ? DEFAULT_HEIGHT_M : round3(levels * SampleCampus.STOREY_M);
            Map<String, Object> a = new LinkedHashMap<>();
            a.put("id", id);
            a.put("name", name);
            a.put("street", street);
            a.put("housenumber", number);
            a.put("osm_way", osmWay(f));
            a.put("campus", "SGW");
            a.put("building:levels", levels == null ? null : (Object) Long.valueOf(levels));
            a.put("height_m", height);
            a.put("height_source", levels == null ? "default" : "levels");
            a.put("min_height", SampleCampus.GROUND_H);
            a.put("height", round3(SampleCampus.GROUND_H + height));
            Feature g = new Feature(id, f.geometry(), a);
            for (Building b : out) {
                if (b.id().equals(id)) {
                    throw new InputException(file, 0, 0, "two buildings with the id " + id);
                }
            }
            out.add(new Building(id, name, levels, height, g));
            features.add(g);
        }
        List<String> names = List.of("id", "name", "street", "housenumber", "osm_way", "campus", "building:levels",
                "height_m", "height_source", "min_height", "height");
        return new CampusFootprints(List.copyOf(out), new FeatureLayer(file.getFileName().toString(),
                "concordia_sgw_buildings", Crs.MTM8, names, features, List.of()));
    }

    void write(Path file) throws IOException {
        GeoJsonLayers.write(file, layer, false);
    }

    Building byId(String id) {
        for (Building b : buildings) {
            if (b.id().equals(id)) {
                return b;
            }
        }
        throw new IllegalArgumentException("the footprints have no building " + id);
    }

    /** Concordia's building code from the key or name, else an id from the OSM way or the position. */
    static String idOf(Feature f, int index) {
        String own = f.text("id");
        if (own != null && !own.isBlank()) {
            return own;
        }
        String key = f.text("key") == null ? "" : f.text("key");
        String name = f.text("name") == null ? "" : f.text("name");
        Matcher m = CODE.matcher(key);
        if (m.matches()) {
            return m.group(1);
        }
        m = CODE_BUILDING.matcher(name);
        if (m.matches()) {
            return m.group(1);
        }
        if (name.contains("Sœurs grises") || name.contains("Soeurs grises")) {
            return "GN"; // Concordia's code for the Grey Nuns Building
        }
        Long way = osmWay(f);
        if (way != null) {
            return "W" + way;
        }
        return "SGW-" + index;
    }

    static String nameOf(Feature f) {
        String name = f.text("name") == null ? "" : f.text("name").strip();
        if (f.text("id") != null) {
            return name;
        }
        if (WAY.matcher(name).matches()) {
            return "Unnamed building (OpenStreetMap way " + WAY.matcher(name).replaceAll("$1") + ")";
        }
        if (name.isEmpty()) {
            String street = f.text("street") == null ? "" : f.text("street").strip();
            String number = f.text("housenumber") == null ? "" : f.text("housenumber").strip();
            return ("Unnamed building, " + number + " " + street).strip();
        }
        return name;
    }

    static Long osmWay(Feature f) {
        Object w = f.attributes().get("osm_way");
        if (w instanceof Number n && Double.isFinite(n.doubleValue())) {
            return (long) n.doubleValue();
        }
        String key = f.text("key");
        if (key != null) {
            Matcher m = WAY.matcher(key);
            if (m.matches()) {
                return Long.parseLong(m.group(1));
            }
        }
        return null;
    }

    static double round3(double d) {
        return Double.parseDouble(String.format(Locale.ROOT, "%.3f", d));
    }
}
