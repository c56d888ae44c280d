package org.indoorar.scene.vrml;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Deque;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.scene.vrml.WalkedScene.LightUse;
import org.indoorar.scene.vrml.WalkedScene.ShapeUse;
import org.indoorar.scene.vrml.WalkedScene.ViewpointUse;
import org.indoorar.scene.vrml.geometry.Transforms;
import org.indoorar.scene.vrml.parse.NodeBudget;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.indoorar.scene.vrml.parse.VrmlParser;
import org.indoorar.scene.vrml.parse.VrmlScene;
import org.joml.Matrix4d;

/**
 * Pass 1: walks the scene graph from its roots through grouping nodes, Transforms and Inlines,
 * and lists every use of a Shape, a light and a Viewpoint with its whole transform. Named groups
 * become nodes of the glTF tree; unnamed ones merge into their parent. Inline files are resolved
 * by {@link LocalFiles} (relative to the file naming them, never outside the allowed folders),
 * read and parsed once however often they are used, and an Inline that includes itself is
 * reported, not expanded. The walk is as deep as the nesting, which {@link VrmlLimits#maxNesting()}
 * bounds (Inlines included); the node uses it visits, the nodes it parses and the files it inlines
 * are bounded by the limits too.
 */
final class SceneWalker {

    private final ConvertOptions options;
    private final VrmlLimits limits;
    private final Warnings warnings;
    private final LocalFiles files;
    private final NodeBudget budget;
    private long uses;
    private final Map<Path, VrmlScene> inlineCache = new HashMap<>();
    private final Deque<Path> inlineStack = new ArrayDeque<>();
    private final List<ShapeUse> shapes = new ArrayList<>();
    private final List<LightUse> lights = new ArrayList<>();
    private final List<ViewpointUse> viewpoints = new ArrayList<>();
    private VrmlNode navigationInfo;

    private SceneWalker(ConvertOptions options, Warnings warnings, LocalFiles files, NodeBudget budget) {
        this.options = options;
        this.limits = options.limits();
        this.warnings = warnings;
        this.files = files;
        this.budget = budget;
    }

    /**
     * Walks {@code scene} (and the Inlines it names, resolved by {@code files} and parsed within
     * {@code budget}, the budget the scene itself was parsed in).
     */
    static WalkedScene walk(VrmlScene scene, ConvertOptions options, Warnings warnings, LocalFiles files,
                            NodeBudget budget) throws IOException, VrmlException {
        SceneWalker w = new SceneWalker(options, warnings, files, budget);
        TreeNode root = new TreeNode(null, null);
        if (scene.file() != null) {
            Path main = scene.file().toAbsolutePath().normalize();
            try {
                main = main.toRealPath();
            } catch (IOException e) {
                // parsed from text under a file name that is not there: nothing can inline it
            }
            w.inlineStack.push(main);
        }
        for (VrmlNode n : scene.roots()) {
            w.walk(n, new Matrix4d(), root, 0);
        }
        return new WalkedScene(root, w.shapes, w.lights, w.viewpoints, w.navigationInfo);
    }

    private void walk(VrmlNode n, Matrix4d m, TreeNode parent, int depth) throws IOException, VrmlException {
        if (n == null) {
            return;
        }
        if (depth >= limits.maxNesting()) {
            throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), "nodes nested more than "
                    + limits.maxNesting() + " deep (Inlines included), the limit");
        }
        if (++uses > limits.maxNodes()) {
            throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), "the scene draws more than "
                    + VrmlLimits.count(limits.maxNodes()) + " node uses (a USE'd or inlined node counts at each use), "
                    + "the limit of one conversion");
        }
        switch (n.typeName()) {
            case "Group", "Anchor", "Billboard", "Collision" -> {
                TreeNode g = parent.group(n);
                for (VrmlNode c : n.nodes("children")) {
                    walk(c, m, g, depth + 1);
                }
            }
            case "Transform" -> {
                Matrix4d mm = new Matrix4d(m).mul(Transforms.transform(n));
                TreeNode g = parent.group(n);
                for (VrmlNode c : n.nodes("children")) {
                    walk(c, mm, g, depth + 1);
                }
            }
            case "Switch" -> {
                TreeNode g = parent.group(n);
                int which = n.int32("whichChoice", -1);
                List<VrmlNode> choice = n.nodes("choice");
                if (which >= 0 && which < choice.size()) {
                    walk(choice.get(which), m, g, depth + 1);
                }
            }
            case "LOD" -> {
                TreeNode g = parent.group(n);
                List<VrmlNode> levels = n.nodes("level");
                if (!levels.isEmpty()) {
                    walk(levels.get(0), m, g, depth + 1);
                }
                if (levels.size() > 1) {
                    warnings.once("LOD", n.pos(), "LOD: only the most detailed level is converted");
                }
            }
            case "Inline" -> inline(n, m, parent, depth);
            case "Shape" -> shapes.add(new ShapeUse(n, new Matrix4d(m), parent));
            case "DirectionalLight", "PointLight", "SpotLight" -> lights.add(new LightUse(n, new Matrix4d(m), parent));
            case "Viewpoint" -> viewpoint(n, m, parent);
            case "NavigationInfo" -> {
                // VRML binds the first NavigationInfo of the main file; those of Inlines are not bound
                if (navigationInfo == null && inlineStack.size() <= 1) {
                    navigationInfo = n;
                }
                warnings.once(n.typeName(), n.pos(), "NavigationInfo: only avatarSize and visibilityLimit are kept "
                        + "(the cameras' clipping planes)");
            }
            case "Background", "Fog", "Sound", "AudioClip", "Text", "FontStyle", "MovieTexture" ->
                    warnings.once(n.typeName(), n.pos(), n.typeName() + " is not converted");
            case "WorldInfo", "Script", "TimeSensor", "TouchSensor", "PlaneSensor", "SphereSensor", "CylinderSensor",
                 "ProximitySensor", "VisibilitySensor", "ColorInterpolator", "CoordinateInterpolator",
                 "NormalInterpolator", "OrientationInterpolator", "PositionInterpolator", "ScalarInterpolator" -> {
                // behaviour only: nothing to draw (Script and ROUTE warnings come from the parser)
            }
            default -> warnings.once("child:" + n.typeName(), n.pos(), n.typeName()
                    + " is not a child node; ignored where a child node is expected");
        }
    }

    private void inline(VrmlNode n, Matrix4d m, TreeNode parent, int depth) throws IOException, VrmlException {
        if (!options.followInlines()) {
            return;
        }
        List<String> urls = n.strings("url");
        if (urls.isEmpty()) {
            return; // an empty Inline is legal and draws nothing
        }
        int refused = 0;
        for (String url : urls) {
            LocalFiles.Target target = files.resolve(url, n.pos().file(), true);
            switch (target.kind()) {
                case REMOTE -> {
                    warnings.add(n.pos(), "Inline " + url.trim() + ": only local files are read");
                    continue;
                }
                case REFUSED -> {
                    warnings.add(n.pos(), LocalFiles.refused("Inline", url));
                    refused++;
                    continue;
                }
                case MISSING -> {
                    continue;
                }
                default -> {
                    // LOCAL: read below
                }
            }
            Path p = target.path();
            if (inlineStack.contains(p)) {
                warnings.add(n.pos(), "Inline " + url + " includes itself (cycle " + cycleText(p)
                        + "): not expanded again");
                return;
            }
            VrmlScene sc = inlineCache.get(p);
            if (sc == null) {
                if (inlineCache.size() >= limits.maxInlineFiles()) {
                    throw new VrmlException(n.pos().file(), n.pos().line(), n.pos().column(), "more than "
                            + VrmlLimits.count(limits.maxInlineFiles()) + " files through Inline, the limit of one "
                            + "conversion");
                }
                sc = VrmlParser.parse(p, budget);
                inlineCache.put(p, sc);
                warnings.addAll(sc.warnings());
            }
            TreeNode g = parent.group(n);
            inlineStack.push(p);
            try {
                for (VrmlNode c : sc.roots()) {
                    walk(c, m, g, depth + 1);
                }
            } finally {
                inlineStack.pop();
            }
            return;
        }
        if (refused < urls.size()) { // a refused URL has had its warning
            warnings.add(n.pos(), "Inline: none of " + urls + " is a readable local file");
        }
    }

    private String cycleText(Path p) {
        StringBuilder sb = new StringBuilder();
        List<Path> stack = new ArrayList<>(inlineStack);
        Collections.reverse(stack);
        for (Path s : stack) {
            sb.append(s.getFileName()).append(" -> ");
        }
        return sb.append(p.getFileName()).toString();
    }

    /** A Viewpoint's node is placed now (keeping its order among its siblings); its camera is made in pass 2. */
    private void viewpoint(VrmlNode n, Matrix4d m, TreeNode parent) {
        String description = n.string("description", "");
        TreeNode v = new TreeNode(n.defName() != null ? n.defName() : description.isBlank() ? null : description,
                n.pos());
        viewpoints.add(new ViewpointUse(n, new Matrix4d(m), v));
        parent.children.add(v);
    }
}
