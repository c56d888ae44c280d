package org.indoorar.scene.video;

import com.jme3.asset.AssetManager;
import com.jme3.light.AmbientLight;
import com.jme3.light.Light;
import com.jme3.light.PointLight;
import com.jme3.material.Material;
import com.jme3.material.RenderState;
import com.jme3.math.ColorRGBA;
import com.jme3.scene.Node;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.scene.graph.JmeSiteFrame;

/**
 * The built-in corridor of the recordings: 15 m long along +E, 3.2 m wide, a false ceiling at
 * 2.7 m; painted walls, vinyl floor tiles, ceiling panels with luminaires every 2.5 m (a point light
 * under each, and an ambient), five wood doors with frames, skirting boards, a few posters.
 *
 * <p>Its markers (DICT_4X4_50, 200 mm black squares, centres 1.55 m above the floor, 1 mm in
 * front of the wall so the sheet does not fight the wall for depth): ids 1 to 4 on the north wall
 * at E = 3.0, 7.0, 8.2, 12.5 (facing south); ids 5 and 6 on the south wall at E = 5.0, 10.0
 * (facing north); id 7 on the ceiling at E = 10, on the centre line between two luminaires (facing down, up = east); ids 8
 * and 9 on the east end wall at N = +0.6 and +1.2 (facing west). The world is MTM zone 8
 * (EPSG:32188) coordinates around {@link #ORIGIN}: real magnitudes, so every recording runs through
 * the world-to-site arithmetic.
 */
public final class Corridor {

    /** The corridor's origin: floor level, west end, on the centre line (E, N, H metres). */
    public static final Vec3 ORIGIN = new Vec3(300_120.0, 5_040_310.0, 42.0);
    public static final double LENGTH = 15.0;
    public static final double HALF_WIDTH = 1.6;
    public static final double HEIGHT = 2.7;
    public static final double MARKER_HEIGHT = 1.55;
    public static final double MARKER_SIDE_MM = 200;
    /** How far the marker sheets stand in front of their wall, metres. */
    public static final double SHEET_OFFSET = 0.001;
    /** The ceiling marker's E, metres from the west end (between the luminaires at 8.75 and 11.25). */
    public static final double CEILING_MARKER_E = 10.0;
    /** Luminaires along the centre line, E metres from the west end. */
    static final double[] LIGHTS_E = {1.25, 3.75, 6.25, 8.75, 11.25, 13.75};

    private Corridor() {
    }

    /** A point of the corridor: metres east of its west end, north of its centre line, above its floor. */
    public static Vec3 at(double along, double north, double up) {
        return ORIGIN.plus(new Vec3(along, north, up));
    }

    /**
     * The site frame the corridor renders in: its middle, at eye height, so every site-local
     * coordinate is under 8 m and rounds to a float within half a micrometre.
     */
    public static JmeSiteFrame siteFrame() {
        return JmeSiteFrame.at(at(LENGTH / 2, 0, 1.5));
    }

    /** The corridor's markers as a v2 library (EPSG:32188, DICT_4X4_50). */
    public static MarkerLibrary library() {
        List<MarkerEntry> m = new ArrayList<>();
        Vec3 south = new Vec3(0, -1, 0);
        Vec3 north = new Vec3(0, 1, 0);
        Vec3 up = Vec3.UNIT_Z;
        double[] northWall = {3.0, 7.0, 8.2, 12.5};
        int id = 1;
        for (double e : northWall) {
            m.add(marker(id++, "north wall E " + e, at(e, HALF_WIDTH - SHEET_OFFSET, MARKER_HEIGHT), south, up));
        }
        for (double e : new double[] {5.0, 10.0}) {
            m.add(marker(id++, "south wall E " + e, at(e, -HALF_WIDTH + SHEET_OFFSET, MARKER_HEIGHT), north, up));
        }
        m.add(marker(id++, "ceiling E 10", at(CEILING_MARKER_E, 0, HEIGHT - SHEET_OFFSET), new Vec3(0, 0, -1), Vec3.UNIT_X));
        for (double n : new double[] {0.6, 1.2}) {
            m.add(marker(id++, "east end wall N " + n, at(LENGTH - SHEET_OFFSET, n, MARKER_HEIGHT), new Vec3(-1, 0, 0),
                    up));
        }
        return new MarkerLibrary(MarkerLibrary.DEFAULT_CRS, ArucoDictionary.DICT_4X4_50, m);
    }

    private static MarkerEntry marker(int id, String caption, Vec3 location, Vec3 normal, Vec3 up) {
        return new MarkerEntry(id, "corridor-" + id, caption, MARKER_SIDE_MM, location, normal, up, null, null, null,
                null, null);
    }

    /** The corridor's lights: an ambient and a point light under each luminaire (jME coordinates of {@code site}). */
    static List<Light> lights(JmeSiteFrame site) {
        List<Light> out = new ArrayList<>();
        out.add(new AmbientLight(new ColorRGBA(0.32f, 0.32f, 0.31f, 1)));
        for (double e : LIGHTS_E) {
            PointLight p = new PointLight(site.worldToJme(at(e, 0, HEIGHT - 0.15)), new ColorRGBA(0.62f, 0.61f, 0.57f, 1),
                    6.5f);
            out.add(p);
        }
        return out;
    }

    /** Builds the corridor's geometry (no lights, no markers) in {@code site}; call on the render thread. */
    static Node build(JmeSiteFrame site, AssetManager assets, long seed, int anisotropy) {
        Node n = new Node("corridor");
        Material wall = lit(assets, SceneTextures.texture(SceneTextures.paint(512, 214, 206, 186, 16, 4, seed), true,
                anisotropy));
        Material endWall = lit(assets, SceneTextures.texture(SceneTextures.paint(512, 170, 190, 196, 14, 4, seed + 1),
                true, anisotropy));
        Material floor = lit(assets, SceneTextures.texture(SceneTextures.floorTiles(1024, 4, seed + 2), true, anisotropy));
        Material ceiling = lit(assets, SceneTextures.texture(SceneTextures.ceilingPanels(512, 4, seed + 3), true,
                anisotropy));
        // the ceiling gets its light from the walls and floor as much as from the lamps: more ambient
        ceiling.setColor("Ambient", ColorRGBA.White.mult(1.9f));
        Material wood = lit(assets, SceneTextures.texture(SceneTextures.wood(256, seed + 4), true, anisotropy));
        Material frame = plain(assets, new ColorRGBA(0.36f, 0.36f, 0.38f, 1));
        Material skirting = plain(assets, new ColorRGBA(0.22f, 0.2f, 0.19f, 1));
        Material lamp = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
        lamp.setColor("Color", new ColorRGBA(1f, 0.99f, 0.95f, 1));
        double w = HALF_WIDTH;
        Vec3 e = new Vec3(1, 0, 0);
        Vec3 nth = new Vec3(0, 1, 0);
        Vec3 up = Vec3.UNIT_Z;
        // floor (facing up), ceiling (facing down); 0.5 m floor tiles, 0.6 m ceiling panels
        n.attachChild(WorldQuads.quad("floor", site, at(0, -w, 0), e.times(LENGTH), nth.times(2 * w), 2, 2, 0, 0.1, floor));
        n.attachChild(WorldQuads.quad("ceiling", site, at(0, w, HEIGHT), e.times(LENGTH), nth.times(-2 * w), 2.4, 2.4, 0,
                0.2, ceiling));
        // walls, each seen from inside: looking north the right is east, looking south it is west
        n.attachChild(WorldQuads.quad("north wall", site, at(0, w, 0), e.times(LENGTH), up.times(HEIGHT), 2, 2, 0.3,
                0, wall));
        n.attachChild(WorldQuads.quad("south wall", site, at(LENGTH, -w, 0), e.times(-LENGTH), up.times(HEIGHT), 2, 2, 0.7, 0,
                wall));
        n.attachChild(WorldQuads.quad("west wall", site, at(0, -w, 0), nth.times(2 * w), up.times(HEIGHT), 2, 2, 0, 0,
                endWall));
        n.attachChild(WorldQuads.quad("east wall", site, at(LENGTH, w, 0), nth.times(-2 * w), up.times(HEIGHT), 2, 2, 0.5,
                0, endWall));
        // skirting boards, 10 cm, 8 mm in front of the walls
        double s = 0.008;
        n.attachChild(WorldQuads.quad("skirting N", site, at(0, w - s, 0), e.times(LENGTH), up.times(0.1), skirting));
        n.attachChild(WorldQuads.quad("skirting S", site, at(LENGTH, -w + s, 0), e.times(-LENGTH), up.times(0.1), skirting));
        n.attachChild(WorldQuads.quad("skirting W", site, at(s, -w, 0), nth.times(2 * w), up.times(0.1), skirting));
        n.attachChild(WorldQuads.quad("skirting E", site, at(LENGTH - s, w, 0), nth.times(-2 * w), up.times(0.1),
                skirting));
        // doors: 0.9 x 2.1 m wood leaves 5 mm off the wall in 6 cm frames 10 mm off it
        for (double d : new double[] {5.0, 10.3}) {
            door(n, site, d, true, wood, frame);
        }
        for (double d : new double[] {2.5, 7.5, 12.5}) {
            door(n, site, d, false, wood, frame);
        }
        // posters: coloured paint sheets, nothing a detector would take for a marker
        poster(n, site, assets, at(9.0, w - 0.002, 1.2), e.times(0.6), up.times(0.85), seed + 10, 60, 110, 170,
                anisotropy);
        poster(n, site, assets, at(4.4, -w + 0.002, 1.25), e.times(-0.7), up.times(0.5), seed + 11, 190, 80, 60, anisotropy);
        poster(n, site, assets, at(13.7, w - 0.002, 1.1), e.times(0.5), up.times(0.7), seed + 12, 80, 150, 90,
                anisotropy);
        // luminaires: 0.6 x 1.2 m panels 5 mm under the ceiling
        for (double l : LIGHTS_E) {
            n.attachChild(WorldQuads.quad("luminaire", site, at(l - 0.6, 0.3, HEIGHT - 0.005), e.times(1.2),
                    nth.times(-0.6), lamp));
        }
        return n;
    }

    private static void door(Node n, JmeSiteFrame site, double centre, boolean northWall, Material wood, Material frame) {
        double w = HALF_WIDTH;
        Vec3 up = Vec3.UNIT_Z;
        // right: the direction along the wall to the viewer's right, looking at the wall from inside
        Vec3 right = northWall ? new Vec3(1, 0, 0) : new Vec3(-1, 0, 0);
        double wallN = northWall ? w : -w;
        double inward = northWall ? -1 : 1;
        Vec3 leafLeft = at(centre, wallN + inward * 0.005, 0).minus(right.times(0.45));
        n.attachChild(WorldQuads.quad("door leaf", site, leafLeft, right.times(0.9), up.times(2.1), 0.9, 2.1, 0, 0, wood));
        Vec3 frameLeft = at(centre, wallN + inward * 0.010, 0).minus(right.times(0.51));
        n.attachChild(WorldQuads.quad("door frame L", site, frameLeft, right.times(0.06), up.times(2.16), frame));
        n.attachChild(WorldQuads.quad("door frame R", site, frameLeft.plus(right.times(0.96)), right.times(0.06),
                up.times(2.16), frame));
        n.attachChild(WorldQuads.quad("door frame T", site, frameLeft.plus(up.times(2.1)), right.times(1.02), up.times(0.06),
                frame));
        // a handle: a small dark plate
        Vec3 handle = at(centre, wallN + inward * 0.012, 1.0).plus(right.times(0.33));
        n.attachChild(WorldQuads.quad("door handle", site, handle, right.times(0.05), up.times(0.16), frame));
    }

    private static void poster(Node n, JmeSiteFrame site, AssetManager assets, Vec3 bottomLeft, Vec3 right, Vec3 up,
                               long seed, int r, int g, int b, int anisotropy) {
        Material m = lit(assets, SceneTextures.texture(SceneTextures.paint(256, r, g, b, 60, 6, seed), false, anisotropy));
        n.attachChild(WorldQuads.quad("poster", site, bottomLeft, right, up, m));
    }

    /** A lit (per-pixel Phong) material with a diffuse map. */
    static Material lit(AssetManager assets, com.jme3.texture.Texture2D tex) {
        Material m = new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
        m.setTexture("DiffuseMap", tex);
        m.setBoolean("UseMaterialColors", true);
        m.setColor("Diffuse", ColorRGBA.White);
        m.setColor("Ambient", ColorRGBA.White);
        m.setColor("Specular", new ColorRGBA(0.08f, 0.08f, 0.08f, 1));
        m.setFloat("Shininess", 12f);
        return m;
    }

    /** A lit material of one colour. */
    static Material plain(AssetManager assets, ColorRGBA c) {
        Material m = new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
        m.setBoolean("UseMaterialColors", true);
        m.setColor("Diffuse", c);
        m.setColor("Ambient", c);
        m.setColor("Specular", new ColorRGBA(0.05f, 0.05f, 0.05f, 1));
        m.setFloat("Shininess", 8f);
        m.getAdditionalRenderState().setFaceCullMode(RenderState.FaceCullMode.Back);
        return m;
    }
}
