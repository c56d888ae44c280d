package org.indoorar.app.ar;

import com.jme3.app.SimpleApplication;
import com.jme3.asset.AssetManager;
import com.jme3.bounding.BoundingBox;
import com.jme3.bounding.BoundingVolume;
import com.jme3.material.Material;
import com.jme3.material.TechniqueDef;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.material.RenderState.FaceCullMode;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Ray;
import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CancellationException;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import java.util.regex.Pattern;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.scene.aug.BuildingNames;
import org.indoorar.scene.aug.CaptionControl;
import org.indoorar.scene.aug.Captions;
import org.indoorar.scene.aug.LabelDeclutter;
import org.indoorar.scene.aug.Shapes3D;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.graph.LoadedModel;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.pick.PickResult;
import org.indoorar.scene.pick.Picker;
import org.indoorar.scene.place.Placement;
import org.indoorar.scene.render.SceneViewState;

/**
 * The campus as a jME scene: its models placed in the world (each with its {@code .placement}
 * when it has one), and the augmentation the inspector sees over them: the marker captions of the
 * library facing the viewer, the HVAC ducts and diffusers (moved out of the model into the
 * augmentation branch, so AR mode draws them over the false ceiling that hides them), the defect
 * spheres coloured by severity, the highlight of the picked element and the building names.
 *
 * <p>Life cycle: {@link #prepare} on a worker (reads the files, builds the detached graph; no GL);
 * then {@link #attach} on the render thread of the application that draws it, and from then on every
 * other method on that render thread ({@code app.enqueue}), until {@link #detach}.
 *
 * <p>VR mode draws the augmentation depth-tested with the model ({@link #setAugmentationOnTop}
 * false, the default): the ducts are hidden by the ceiling as in the building. AR mode draws it
 * on top, over a model made transparent ({@link #setTransparency}).
 */
public final class CampusScene {

    /**
     * Element ids moved from the model into the augmentation: the HVAC ducts and diffusers (the
     * sample floor names them {@code EV5-DUCT-S1}, {@code EV5-DIFF-R03}, ...).
     */
    public static final Pattern HVAC_IDS = Pattern.compile("(?i).*-(DUCT|DIFF)-.*");

    /** Radius of a defect sphere, metres. */
    public static final float DEFECT_RADIUS = 0.12f;

    private final Campus campus;
    private final MarkerLibrary library;
    private final JmeSiteFrame site;
    private final SceneGraph graph;
    private final AssetManager assets;
    private final List<LoadedModel> models;
    private final List<Path> interiors;
    private final Node hvac = new Node("hvac");
    private final Node defects = new Node("defects");
    private final Node highlightNode = new Node("highlight");
    private final Node captions = new Node("marker-captions");
    private final Map<Long, Spatial> defectSpheres = new HashMap<>();
    private final List<String> hvacIds = new ArrayList<>();
    private final List<String> hiddenBuildings = new ArrayList<>();
    private SimpleApplication app;
    private SceneViewState view;
    private BuildingNames names;
    private boolean onTop;
    private double transparency;
    private String highlighted;
    private boolean namesWanted = true;

    private CampusScene(Campus campus, MarkerLibrary library, JmeSiteFrame site, SceneGraph graph, AssetManager assets,
                        List<LoadedModel> models, List<Path> interiors) {
        this.campus = campus;
        this.library = library;
        this.site = site;
        this.graph = graph;
        this.assets = assets;
        this.models = List.copyOf(models);
        this.interiors = List.copyOf(interiors);
    }

    /**
     * Reads the campus's .glb models, their placements and the marker library and builds the
     * detached scene (worker thread; no GL needed).
     *
     * @param progress  told what is being read, one message a step (any thread's consumer: it is called here)
     * @param cancelled polled between steps
     * @throws CancellationException when {@code cancelled} turns true
     * @throws IOException           when a model cannot be read (bad input is an {@code InputException})
     */
    public static CampusScene prepare(Campus campus, AssetManager assets, Consumer<String> progress,
                                      BooleanSupplier cancelled) throws IOException {
        Objects.requireNonNull(campus, "campus");
        Objects.requireNonNull(assets, "assets");
        Consumer<String> say = progress != null ? progress : s -> { };
        BooleanSupplier stop = cancelled != null ? cancelled : () -> false;
        check(stop);
        say.accept("reading the marker library " + campus.library().getFileName());
        MarkerLibrary lib = MarkerLibraryXml.load(campus.library());
        check(stop);
        JmeSiteFrame site = siteFrameOf(campus, lib);
        SceneGraph graph = new SceneGraph(site, assets);
        GlbLoader loader = new GlbLoader(assets);
        List<LoadedModel> loaded = new ArrayList<>();
        List<Path> interiors = new ArrayList<>();
        int i = 0;
        for (Path m : campus.models()) {
            check(stop);
            i++;
            say.accept("loading model " + i + " of " + campus.models().size() + ": " + m.getFileName());
            loaded.add(graph.load(loader, m));
            if (Files.isRegularFile(Placement.fileFor(m))) {
                interiors.add(m.toAbsolutePath().normalize());
            }
        }
        check(stop);
        say.accept("moving the HVAC ducts and diffusers into the augmentation");
        CampusScene scene = new CampusScene(campus, lib, site, graph, assets, loaded, interiors);
        List<String> moved = scene.moveHvac();
        scene.hideBuildingsAroundInteriors();
        graph.addAugmentation(scene.hvac);
        graph.addAugmentation(scene.defects);
        graph.addAugmentation(scene.highlightNode);
        graph.update(0);
        say.accept("campus ready: " + loaded.size() + " models, " + lib.size() + " markers, " + moved.size()
                + " HVAC elements in the augmentation");
        return scene;
    }

    private static void check(BooleanSupplier cancelled) {
        if (cancelled.getAsBoolean()) {
            throw new CancellationException("loading the campus was cancelled");
        }
    }

    /**
     * The site frame: at the first marker of the library (whole metres), so the floats jME holds are
     * small where the inspector walks; the first model's origin when the library has no marker.
     */
    static JmeSiteFrame siteFrameOf(Campus campus, MarkerLibrary lib) throws IOException {
        if (lib.size() > 0) {
            Vec3 p = lib.get(0).location();
            return new JmeSiteFrame(Math.rint(p.x()), Math.rint(p.y()), Math.rint(p.z()));
        }
        org.indoorar.gltf.Origin o = org.indoorar.gltf.GlbFile.read(campus.models().get(0)).origin();
        return new JmeSiteFrame(o.easting(), o.northing(), o.height());
    }

    /** Moves the HVAC elements out of the model into {@link #hvac}, keeping where they are; returns their ids. */
    private List<String> moveHvac() {
        graph.model().updateGeometricState();
        List<Spatial> found = new ArrayList<>();
        graph.model().depthFirstTraversal(s -> {
            String id = ElementIds.own(s);
            if (id != null && HVAC_IDS.matcher(id).matches() && !insideAny(s, found)) {
                found.add(s);
            }
        });
        List<String> ids = new ArrayList<>();
        for (Spatial s : found) {
            com.jme3.math.Transform world = s.getWorldTransform().clone();
            s.removeFromParent();
            s.setLocalTransform(world);
            hvac.attachChild(s);
            ids.add(ElementIds.own(s));
        }
        hvacIds.addAll(ids);
        return ids;
    }

    /**
     * Hides the GIS block of each building an interior lies in (its footprint holds the interior's
     * centre): the block's walls and roof would hide the interior it stands for.
     */
    private void hideBuildingsAroundInteriors() {
        graph.model().updateGeometricState();
        List<Vector3f> centres = new ArrayList<>();
        for (LoadedModel m : models) {
            if (interiors.contains(m.file()) && holderOf(m.spatial()).getWorldBound() instanceof BoundingBox b) {
                centres.add(b.getCenter().clone());
            }
        }
        for (LoadedModel m : models) {
            if (interiors.contains(m.file())) {
                continue;
            }
            m.spatial().depthFirstTraversal(s -> {
                if (s.getUserData(BuildingNames.NAME_KEY) instanceof String && s.getWorldBound() instanceof BoundingBox b) {
                    for (Vector3f c : centres) {
                        if (Math.abs(c.x - b.getCenter().x) <= b.getXExtent() && Math.abs(c.z - b.getCenter().z) <= b.getZExtent()) {
                            s.setCullHint(Spatial.CullHint.Always);
                            hiddenBuildings.add(ElementIds.of(s) != null ? ElementIds.of(s) : s.getName());
                            break;
                        }
                    }
                }
            });
        }
    }

    /** The buildings (element ids) hidden because an interior stands in them. */
    public List<String> hiddenBuildings() {
        return List.copyOf(hiddenBuildings);
    }

    private static boolean insideAny(Spatial s, List<Spatial> roots) {
        for (Spatial p = s.getParent(); p != null; p = p.getParent()) {
            if (roots.contains(p)) {
                return true;
            }
        }
        return false;
    }

    // ------------------------------------------------------------------ render thread from here on

    /**
     * Attaches the scene to an application (render thread): its {@link SceneViewState}, the marker
     * captions and the building names facing the application's camera.
     */
    public void attach(SimpleApplication application) {
        if (app != null) {
            throw new IllegalStateException("the campus scene is attached already");
        }
        app = Objects.requireNonNull(application, "application");
        // One pass for all of the scene's lights (an ambient, a sun and a fill) instead of one pass each:
        // a third of the drawing on a software renderer, and a transparent model blended once, not thrice.
        app.getRenderManager().setPreferredLightMode(TechniqueDef.LightMode.SinglePass);
        app.getRenderManager().setSinglePassLightBatchSize(4);
        Camera cam = app.getCamera();
        float minPx = CaptionControl.thesisMinimumPixels(cam.getHeight());
        buildCaptions(cam, minPx);
        graph.addAugmentation(captions);
        names = new BuildingNames(graph, assets, cam, 3f, minPx);
        names.setShown(namesWanted && !onTop);
        view = new SceneViewState(graph, onTop);
        view.setBackground(new ColorRGBA(0.85f, 0.88f, 0.92f, 1));
        app.getStateManager().attach(view);
        graph.update(0);
    }

    /** Detaches the scene from its application (render thread). */
    public void detach() {
        if (app == null) {
            return;
        }
        app.getStateManager().detach(view);
        names.setShown(false);
        graph.removeAugmentation(captions);
        captions.detachAllChildren();
        app = null;
        view = null;
        names = null;
    }

    /** The marker captions: each library marker's Caption (its id when it has none) just above its sheet. */
    private void buildCaptions(Camera cam, float minPx) {
        captions.detachAllChildren();
        ColorRGBA colour = new ColorRGBA(1f, 0.95f, 0.35f, 1f);
        for (MarkerEntry m : library.markers()) {
            String text = m.caption().isBlank() ? "Marker " + m.markerId() : m.caption();
            Vec3 up = m.up().normalized();
            Vec3 n = m.normal().normalized();
            Vec3 anchor = m.location().plus(up.times(m.sideMetres() / 2 + 0.10)).plus(n.times(0.03));
            Node c = Captions.create(assets, text, colour, site.worldToJme(anchor), 0.07f, cam, minPx * 0.6f,
                    m.linkId().isBlank() ? null : m.linkId());
            c.setName("marker-caption:" + m.markerId());
            c.setUserData("indoorar:markerId", m.markerId());
            c.setUserData(LabelDeclutter.GROUP_KEY, "marker:" + m.markerId());
            c.setUserData(LabelDeclutter.SIZE_KEY, m.sideMetres());
            captions.attachChild(c);
        }
        captions.addControl(new LabelDeclutter(cam));
    }

    /** The scene graph (model and augmentation roots). */
    public SceneGraph graph() {
        return graph;
    }

    /** The site frame jME renders in. */
    public JmeSiteFrame site() {
        return site;
    }

    /** The campus it was made from. */
    public Campus campus() {
        return campus;
    }

    /** The campus's marker library. */
    public MarkerLibrary library() {
        return library;
    }

    /** The models loaded, in the campus's order. */
    public List<LoadedModel> models() {
        return models;
    }

    /** The element ids moved from the model into the augmentation (the HVAC ducts and diffusers). */
    public List<String> hvacIds() {
        return List.copyOf(hvacIds);
    }

    /** The node holding the HVAC elements (in the augmentation branch). */
    public Node hvac() {
        return hvac;
    }

    /** The node holding the defect spheres (in the augmentation branch). */
    public Node defects() {
        return defects;
    }

    /** The scene view state while attached, else null. */
    public SceneViewState view() {
        return view;
    }

    /** The building names while attached, else null. */
    public BuildingNames buildingNames() {
        return names;
    }

    /**
     * A good VR start camera (T_WC, OpenCV camera frame) over the floor: above the interiors (the
     * models with a placement; every model when none has one) to the south-west, looking down at
     * their centre, the whole floor in a 60 degree view.
     */
    public Pose overview() {
        graph.model().updateGeometricState();
        graph.augmentation().updateGeometricState();
        BoundingBox box = null;
        for (LoadedModel m : models) {
            if (!interiors.isEmpty() && !interiors.contains(m.file())) {
                continue;
            }
            Spatial s = holderOf(m.spatial());
            BoundingVolume b = s.getWorldBound();
            if (b instanceof BoundingBox bb) {
                box = box == null ? (BoundingBox) bb.clone() : (BoundingBox) box.merge(bb);
            }
        }
        Vector3f centre = box != null ? box.getCenter().clone() : new Vector3f();
        float radius = box != null ? new Vector3f(box.getXExtent(), box.getYExtent(), box.getZExtent()).length() : 10f;
        float dist = 1.7f * radius; // the floor fills most of a view of 45 to 60 degrees
        Vector3f eye = centre.add(new Vector3f(-0.5f, 1.2f, 0.7f).normalizeLocal().multLocal(dist));
        Camera c = new Camera(640, 480);
        c.setLocation(eye);
        c.lookAt(centre, Vector3f.UNIT_Y);
        return CameraConversion.poseOf(c, site);
    }

    private static Spatial holderOf(Spatial s) {
        Spatial top = s;
        while (top.getParent() != null && top.getParent().getParent() != null) {
            top = top.getParent();
        }
        return top;
    }

    /**
     * Picks the element at a screen point of {@code cam} (jME pixels, origin bottom-left): the closest
     * hit of the model (invisible or not) and of the HVAC elements; with the augmentation on top (AR)
     * an HVAC element hit wins, since it is drawn over the model.
     */
    public Optional<PickResult> pick(Camera cam, Vector2f screen) {
        Ray ray = Picker.ray(cam, screen);
        Spatial.CullHint hint = graph.model().getLocalCullHint();
        Optional<PickResult> model;
        try {
            graph.model().setCullHint(Spatial.CullHint.Inherit); // an invisible model is still picked
            graph.model().updateGeometricState();
            model = Picker.pick(graph.model(), ray, site);
        } finally {
            graph.model().setCullHint(hint);
        }
        graph.augmentation().updateGeometricState();
        Optional<PickResult> duct = Picker.pick(hvac, ray, site);
        if (duct.isPresent() && (onTop || model.isEmpty() || duct.get().distance() <= model.get().distance())) {
            return duct;
        }
        return model;
    }

    /** The element highlighted, or null. */
    public String highlighted() {
        return highlighted;
    }

    /**
     * Highlights an element (model or HVAC): its geometry drawn again as a translucent yellow skin
     * with a yellow wireframe, in the augmentation branch, so it shows in AR over a transparent
     * model too. Null clears it. An id not in the scene clears it and is remembered as asked.
     */
    public void highlight(String elementIdOrNull) {
        highlightNode.detachAllChildren();
        highlighted = elementIdOrNull;
        if (elementIdOrNull == null) {
            return;
        }
        graph.model().updateGeometricState();
        graph.augmentation().updateGeometricState();
        List<Spatial> targets = new ArrayList<>();
        for (Node root : List.of(graph.model(), hvac)) {
            root.depthFirstTraversal(s -> {
                if (elementIdOrNull.equals(ElementIds.own(s))) {
                    targets.add(s);
                }
            });
        }
        Material skin = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
        skin.setColor("Color", new ColorRGBA(1f, 0.85f, 0.1f, 0.35f));
        skin.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
        skin.getAdditionalRenderState().setDepthWrite(false);
        skin.getAdditionalRenderState().setFaceCullMode(FaceCullMode.Off);
        skin.getAdditionalRenderState().setPolyOffset(-1, -1);
        Material wire = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
        wire.setColor("Color", new ColorRGBA(1f, 0.8f, 0f, 1f));
        wire.getAdditionalRenderState().setWireframe(true);
        wire.getAdditionalRenderState().setLineWidth(2f);
        wire.getAdditionalRenderState().setFaceCullMode(FaceCullMode.Off);
        wire.getAdditionalRenderState().setPolyOffset(-1, -2);
        for (Spatial t : targets) {
            t.depthFirstTraversal(s -> {
                if (s instanceof Geometry g) {
                    for (Material m : List.of(skin, wire)) {
                        Geometry copy = new Geometry("highlight:" + elementIdOrNull, g.getMesh());
                        copy.setMaterial(m);
                        copy.setLocalTransform(g.getWorldTransform());
                        copy.setQueueBucket(m == skin ? Bucket.Transparent : Bucket.Opaque);
                        ElementIds.set(copy, elementIdOrNull);
                        highlightNode.attachChild(copy);
                    }
                }
            });
        }
        graph.augmentation().updateGeometricState();
    }

    /** The colour of a defect of a severity (low yellow, medium orange, high red; grey for any other). */
    public static ColorRGBA severityColour(String severity) {
        String s = severity == null ? "" : severity.toLowerCase(Locale.ROOT);
        return switch (s) {
            case "low" -> new ColorRGBA(1f, 0.9f, 0.1f, 1f);
            case "medium" -> new ColorRGBA(1f, 0.5f, 0f, 1f);
            case "high" -> new ColorRGBA(0.9f, 0.05f, 0.05f, 1f);
            default -> new ColorRGBA(0.6f, 0.6f, 0.6f, 1f);
        };
    }

    /**
     * Shows a defect as a sphere at its world point, coloured by severity; a defect already shown
     * moves and takes the new colour.
     */
    public void addDefect(long defectId, Vec3 world, String severity) {
        Spatial old = defectSpheres.remove(defectId);
        if (old != null) {
            old.removeFromParent();
        }
        Geometry g = Shapes3D.geometry("defect:" + defectId, new com.jme3.scene.shape.Sphere(16, 24, DEFECT_RADIUS),
                Shapes3D.shaded(assets, severityColour(severity)));
        g.setLocalTranslation(site.worldToJme(world));
        g.setUserData("indoorar:defectId", defectId);
        g.setUserData("indoorar:severity", severity == null ? "" : severity);
        defects.attachChild(g);
        defectSpheres.put(defectId, g);
        graph.addAugmentation(defects); // restyles the new sphere with the branch's style
    }

    /** Removes a defect's sphere (nothing when it is not shown). */
    public void removeDefect(long defectId) {
        Spatial old = defectSpheres.remove(defectId);
        if (old != null) {
            old.removeFromParent();
        }
    }

    /** The model's transparency now (0 opaque .. 1 invisible). */
    public double transparency() {
        return transparency;
    }

    /** The model branch's transparency: 0 opaque, 1 invisible (the augmentation is not touched). */
    public void setTransparency(double t) {
        if (!(t >= 0 && t <= 1)) {
            throw new IllegalArgumentException("transparency must be in [0, 1] (0 opaque, 1 invisible): " + t);
        }
        if (t == transparency && graph.style(Branch.MODEL).transparency() == t) {
            return;
        }
        transparency = t;
        restyleModel();
    }

    /** True when the model is drawn lit (its materials under the scene's lights), false when flat. */
    public boolean modelLit() {
        return graph.style(Branch.MODEL).lit();
    }

    /**
     * Draws the model lit (as authored, under the scene's lights and its own) or flat (unlit base
     * colours and textures). Flat is about ten times cheaper on a software renderer (Mesa llvmpipe:
     * the sample floor at 640x480 lit about 5 frames a second on a loaded 2-core machine, flat over
     * 50), and over video, where the model is a see-through ghost, shading adds little: AR mode
     * draws it flat.
     */
    public void setModelLit(boolean lit) {
        if (lit == modelLit()) {
            return;
        }
        graph.setStyle(Branch.MODEL, graph.style(Branch.MODEL).withLit(lit));
        restyleModel();
    }

    private void restyleModel() {
        graph.setStyle(Branch.MODEL, graph.style(Branch.MODEL).withTransparency(transparency));
        if (transparency > 0 && transparency < 1) {
            // Blended surfaces that write depth: only the nearest wall shows through the video, not
            // every wall behind it stacked up (the styler's materials are its own copies).
            graph.model().depthFirstTraversal(s -> {
                if (s instanceof Geometry g && g.getMaterial() != null) {
                    g.getMaterial().getAdditionalRenderState().setDepthWrite(true);
                }
            });
        }
    }

    /** True when the augmentation is drawn on top of the model (AR). */
    public boolean augmentationOnTop() {
        return onTop;
    }

    /**
     * AR: the augmentation on top of the model; VR: depth-tested with it. The building names are
     * shown in VR only: inside a building, the names of the campus's other buildings drawn over the
     * walls would hide the corridor.
     */
    public void setAugmentationOnTop(boolean top) {
        onTop = top;
        if (view != null) {
            view.setAugmentationOnTop(top);
            names.setShown(namesWanted && !onTop);
        }
    }

    /** True when the building names are wanted (they show in VR mode only). */
    public boolean buildingNamesShown() {
        return namesWanted;
    }

    /** Shows or hides the building names (in VR mode; AR mode never shows them). */
    public void setBuildingNamesShown(boolean on) {
        namesWanted = on;
        if (names != null) {
            names.setShown(namesWanted && !onTop);
        }
    }
}
