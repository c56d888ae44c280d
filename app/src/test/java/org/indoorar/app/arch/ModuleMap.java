package org.indoorar.app.arch;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;

import com.tngtech.archunit.lang.ArchRule;
import java.util.List;

/**
 * The module map of docs/architecture.md as ArchUnit rules, for the classes under a root package
 * ({@code org.indoorar} for the real modules, a fixture package for the test that proves the rules
 * report what they should). Module {@code m} is the package {@code root.m} and everything below it.
 *
 * <p>What is allowed between our modules (a module may always use itself):
 * <pre>
 *   common   nothing of ours
 *   config   common
 *   gltf     common
 *   tracking config, common
 *   scene    config, gltf, common
 *   gis      gltf, common
 *   markers  tracking, config, gis, common (a printed marker's cells come from the tracker's dictionary)
 *   data     common
 *   app      every module; nothing uses app (it is the only module that wires the others)
 * </pre>
 * and what each module never imports from the libraries: tracking no jME (nor LWJGL, its
 * backend), no AWT at all (it does not use java.awt, not even java.awt.image: its images are
 * OpenCV's) and no Swing; scene no OpenCV and no Swing (java.awt.image for captured frames is
 * allowed); gis no jME and no Swing (Java2D drawing for maps is allowed); markers no jME and no
 * Swing; data no jME, no OpenCV, no AWT and no Swing (it is the database, usable on a server); no module but app uses
 * Swing. Only the application's {@code Main} may end the JVM.
 */
final class ModuleMap {

    /** Our modules, in the order of the map. */
    static final List<String> MODULES = List.of("common", "config", "gltf", "tracking", "scene", "gis", "markers", "data",
            "app");

    private static final String[] JME = {"com.jme3..", "org.lwjgl.."};
    private static final String SWING = "javax.swing..";

    private ModuleMap() {
    }

    /** Every rule, each with a description that says what it forbids. */
    static List<ArchRule> rules(String root) {
        return List.of(dependencies(root), everyClassInAModule(root), trackingLibraries(root),
                sceneLibraries(root), gisLibraries(root), markersLibraries(root), dataLibraries(root), onlyAppUsesSwing(root),
                arHasNoSwing(root), panesHaveNoJme(root), onlyMainEndsTheJvm(root));
    }

    /** Which module may use which: the arrows of the map. */
    static ArchRule dependencies(String root) {
        var layers = layeredArchitecture().consideringOnlyDependenciesInLayers();
        for (String m : MODULES) {
            layers = layers.layer(m).definedBy(root + "." + m + "..");
        }
        return layers
                .whereLayer("common").mayNotAccessAnyLayer()
                .whereLayer("config").mayOnlyAccessLayers("common")
                .whereLayer("gltf").mayOnlyAccessLayers("common")
                .whereLayer("tracking").mayOnlyAccessLayers("config", "common")
                .whereLayer("scene").mayOnlyAccessLayers("config", "gltf", "common")
                .whereLayer("gis").mayOnlyAccessLayers("gltf", "common")
                .whereLayer("markers").mayOnlyAccessLayers("tracking", "config", "gis", "common")
                .whereLayer("data").mayOnlyAccessLayers("common")
                .whereLayer("app").mayNotBeAccessedByAnyLayer()
                .as("modules depend only along the module map (common on nothing; config, gltf on common; "
                        + "tracking on config, common; scene on config, gltf, common; gis on gltf, common; "
                        + "markers on tracking, config, gis, common; data on common; nothing on app)");
    }

    /** A class outside every module would escape the other rules. */
    static ArchRule everyClassInAModule(String root) {
        return classes().that().resideInAPackage(root + "..").and().doNotHaveSimpleName("package-info")
                .should().resideInAnyPackage(MODULES.stream().map(m -> root + "." + m + "..").toArray(String[]::new))
                .as("every class belongs to one of the modules " + MODULES);
    }

    static ArchRule trackingLibraries(String root) {
        return noClasses().that().resideInAPackage(root + ".tracking..")
                .should().dependOnClassesThat().resideInAnyPackage(JME[0], JME[1], "java.awt..", SWING)
                .as("tracking never uses jME, AWT or Swing");
    }

    static ArchRule sceneLibraries(String root) {
        return noClasses().that().resideInAPackage(root + ".scene..")
                .should().dependOnClassesThat().resideInAnyPackage("org.opencv..", SWING)
                .as("scene never uses OpenCV or Swing");
    }

    static ArchRule gisLibraries(String root) {
        return noClasses().that().resideInAPackage(root + ".gis..")
                .should().dependOnClassesThat().resideInAnyPackage(JME[0], JME[1], SWING)
                .as("gis never uses jME or Swing (Java2D drawing is allowed)");
    }

    static ArchRule markersLibraries(String root) {
        return noClasses().that().resideInAPackage(root + ".markers..")
                .should().dependOnClassesThat().resideInAnyPackage(JME[0], JME[1], SWING)
                .as("markers never uses jME or Swing");
    }

    static ArchRule dataLibraries(String root) {
        return noClasses().that().resideInAPackage(root + ".data..")
                .should().dependOnClassesThat().resideInAnyPackage(JME[0], JME[1], "org.opencv..", "java.awt..", SWING)
                .as("data never uses jME, OpenCV, AWT or Swing");
    }

    /** The window is the application's: every other module is usable without Swing. */
    static ArchRule onlyAppUsesSwing(String root) {
        return noClasses().that().resideInAPackage(root + "..").and().resideOutsideOfPackage(root + ".app..")
                .should().dependOnClassesThat().resideInAPackage(SWING)
                .as("only app uses Swing");
    }

    /** AR mode also runs without a window ({@code indoorar ar --record}, {@code bench ar}). */
    static ArchRule arHasNoSwing(String root) {
        return noClasses().that().resideInAPackage(root + ".app.ar..")
                .should().dependOnClassesThat().resideInAPackage(SWING)
                .as("app.ar (AR mode, with or without a window) never uses Swing");
    }

    /** The window's Swing panes are usable (and tested) without OpenGL or a camera. */
    static ArchRule panesHaveNoJme(String root) {
        return noClasses().that().resideInAnyPackage(root + ".app.ui.record..", root + ".app.ui.status..",
                        root + ".app.ui.map..", root + ".app.ui.directions..", root + ".app.ui.measure..")
                .should().dependOnClassesThat().resideInAnyPackage(JME[0], JME[1], "org.opencv..")
                .as("the record, status, map, directions and measurement panes never use jME or OpenCV");
    }

    /** System.exit from inside a jME canvas application can deadlock in the shutdown hooks. */
    static ArchRule onlyMainEndsTheJvm(String root) {
        return noClasses().that().resideInAPackage(root + "..").and().doNotHaveFullyQualifiedName(root + ".app.Main")
                .should().callMethod(System.class, "exit", int.class)
                .orShould().callMethod(Runtime.class, "exit", int.class)
                .orShould().callMethod(Runtime.class, "halt", int.class)
                .as("only the application's Main ends the JVM (System.exit, Runtime.exit or halt)");
    }
}
