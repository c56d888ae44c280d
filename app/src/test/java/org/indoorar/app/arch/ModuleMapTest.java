package org.indoorar.app.arch;

import static org.assertj.core.api.Assertions.assertThat;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;
import com.tngtech.archunit.lang.EvaluationResult;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;

/**
 * The build enforces the module map ({@link ModuleMap}) on the main code of every module: app's
 * tests are the one place with all of them on the classpath. A violation fails the build with
 * ArchUnit's report (the class, the dependency and the line).
 *
 * <p>The rules are proved on {@code org.indoorar.app.arch.fixture}: each deliberate violation there
 * is reported by its rule, and the classes that keep the map are not.
 */
class ModuleMapTest {

    private static final String FIXTURE = "org.indoorar.app.arch.fixture";
    /** Modules still being written: one class is enough to prove their code is imported. */
    private static final List<String> NEW_MODULES = List.of("markers", "data");

    private static JavaClasses main;
    private static JavaClasses fixture;

    @BeforeAll
    static void importClasses() {
        main = new ClassFileImporter().withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages("org.indoorar");
        fixture = new ClassFileImporter().importPackages(FIXTURE);
    }

    @Test
    void theMainCodeOfEveryModuleIsImported() {
        // A rule over no classes passes: make sure each module's main code is really there.
        for (String m : ModuleMap.MODULES) {
            assertThat(main.stream().filter(c -> c.getPackageName().startsWith("org.indoorar." + m)).count())
                    .as("classes of module " + m).isGreaterThan(NEW_MODULES.contains(m) ? 0 : 5);
        }
        assertThat(main.stream().filter(c -> c.getPackageName().startsWith("org.indoorar.app.arch"))).isEmpty();
    }

    @TestFactory
    Stream<DynamicTest> theModulesKeepTheMap() {
        return ModuleMap.rules("org.indoorar").stream()
                .map(rule -> DynamicTest.dynamicTest(rule.getDescription(), () -> rule.check(main)));
    }

    /** Each rule reports exactly the fixture's violations of it. */
    @Test
    void everyRuleReportsItsViolations() {
        Map<ArchRule, List<String>> expected = Map.ofEntries(
                Map.entry(ModuleMap.dependencies(FIXTURE), List.of("common.UsesConfig", "gltf.UsesScene",
                        "tracking.UsesGis", "scene.UsesApp", "data.UsesTracking")),
                Map.entry(ModuleMap.everyClassInAModule(FIXTURE), List.of("elsewhere.Stray")),
                Map.entry(ModuleMap.trackingLibraries(FIXTURE), List.of("tracking.ShowsASwingWindow", "tracking.UsesJme",
                        "tracking.ReadsABufferedImage")),
                Map.entry(ModuleMap.sceneLibraries(FIXTURE), List.of("scene.UsesOpenCv")),
                Map.entry(ModuleMap.gisLibraries(FIXTURE), List.of("gis.ShowsASwingMap")),
                Map.entry(ModuleMap.markersLibraries(FIXTURE), List.of("markers.UsesJme")),
                Map.entry(ModuleMap.dataLibraries(FIXTURE), List.of("data.DrawsAnImage")),
                Map.entry(ModuleMap.onlyAppUsesSwing(FIXTURE), List.of("tracking.ShowsASwingWindow", "gis.ShowsASwingMap")),
                Map.entry(ModuleMap.arHasNoSwing(FIXTURE), List.of("app.ar.AsksInADialog")),
                Map.entry(ModuleMap.panesHaveNoJme(FIXTURE), List.of("app.ui.record.UsesJme")),
                Map.entry(ModuleMap.onlyMainEndsTheJvm(FIXTURE), List.of("gis.EndsTheJvm")));
        assertThat(expected).hasSize(ModuleMap.rules(FIXTURE).size());
        List<String> keepers = List.of("common.Value", "config.ReadsCommon", "tracking.DetectsWithOpenCv",
                "scene.DrawsIntoAnImage", "gis.DrawsAMap", "markers.DrawsACode", "data.StoresAValue", "app.Main",
                "app.ShowsTheWindow");
        expected.forEach((rule, offenders) -> {
            EvaluationResult result = rule.evaluate(fixture);
            assertThat(result.hasViolation()).as(rule.getDescription()).isTrue();
            List<String> offending = result.getFailureReport().getDetails().stream()
                    .map(ModuleMapTest::offendingClass).distinct().toList();
            assertThat(offending).as(rule.getDescription() + ": the classes reported")
                    .containsExactlyInAnyOrderElementsOf(offenders.stream().map(o -> FIXTURE + "." + o).toList());
            assertThat(offending).as(rule.getDescription()).noneMatch(c -> keepers.stream()
                    .anyMatch(k -> c.equals(FIXTURE + "." + k)));
        });
    }

    /**
     * The class a line of ArchUnit's report starts from: {@code Class <a.B> ...}, {@code Method
     * <a.B.m(..)> ...} or {@code Constructor <a.B.<init>()> ...}; nested classes count as their outer one.
     */
    private static String offendingClass(String detail) {
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("<([\\w.$]+)(.)").matcher(detail);
        if (!m.find()) {
            throw new AssertionError("no class in: " + detail);
        }
        String name = m.group(1);
        if (m.group(2).equals("(")) {
            name = name.substring(0, name.lastIndexOf('.')); // a method: drop its name
        } else if (name.endsWith(".")) {
            name = name.substring(0, name.length() - 1); // a constructor or initialiser
        }
        int nested = name.indexOf('$');
        return nested >= 0 ? name.substring(0, nested) : name;
    }
}
