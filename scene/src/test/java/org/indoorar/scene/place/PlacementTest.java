package org.indoorar.scene.place;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PlacementTest {

    @TempDir
    Path dir;

    @Test
    void twoPointsRecoverAKnownPlacement() {
        Random rnd = new Random(42);
        for (boolean zUp : new boolean[] {false, true}) {
            for (int k = 0; k < 50; k++) {
                Placement truth = new Placement((rnd.nextDouble() * 2 - 1) * Math.PI, 0.001 + rnd.nextDouble() * 3,
                        297_000 + rnd.nextDouble() * 2000, 5_039_000 + rnd.nextDouble() * 2000, rnd.nextDouble() * 50,
                        zUp);
                double[] a = {rnd.nextDouble() * 100, rnd.nextDouble() * 10, rnd.nextDouble() * 100};
                double[] b = {a[0] + 5 + rnd.nextDouble() * 80, a[1] + rnd.nextDouble() * 10,
                    a[2] - 5 - rnd.nextDouble() * 80};
                double[] wa = truth.toWorld(a[0], a[1], a[2]);
                double[] wb = truth.toWorld(b[0], b[1], b[2]);
                Placement p = Placement.fromTwoPoints(a, b, wa, wb, zUp);
                assertThat(p.alpha()).isCloseTo(truth.alpha(), within(1e-9));
                assertThat(p.scale()).isCloseTo(truth.scale(), within(1e-9 * truth.scale()));
                assertThat(p.heightResidual(b, wb)).isCloseTo(0, within(1e-6));
                double[] c = {rnd.nextDouble() * 50, rnd.nextDouble() * 5, -rnd.nextDouble() * 50};
                double[] wc = p.toWorld(c[0], c[1], c[2]);
                double[] tc = truth.toWorld(c[0], c[1], c[2]);
                for (int i = 0; i < 3; i++) {
                    assertThat(wc[i]).isCloseTo(tc[i], within(1e-6)); // micrometres at 5,000,000 m
                }
                double[] back = p.toModel(wc[0], wc[1], wc[2]);
                for (int i = 0; i < 3; i++) {
                    assertThat(back[i]).isCloseTo(c[i], within(1e-6));
                }
            }
        }
    }

    @Test
    void yUpAndZUpAxes() {
        // A model 10 m along its x axis and 4 m "deep": a quarter turn puts model +x on world north.
        Placement y = Placement.fromTwoPoints(new double[] {0, 0, 0}, new double[] {10, 0, -4},
                new double[] {1000, 2000, 30}, new double[] {1000 - 4, 2000 + 10, 30}, false);
        assertThat(y.alpha()).isCloseTo(Math.PI / 2, within(1e-12));
        assertThat(y.scale()).isCloseTo(1, within(1e-12));
        double[] up = y.toWorld(0, 3, 0); // y-up: model y is height
        assertThat(up).containsExactly(new double[] {1000, 2000, 33}, within(1e-9));
        Placement z = Placement.fromTwoPoints(new double[] {0, 0, 0}, new double[] {10, 4, 0},
                new double[] {1000, 2000, 30}, new double[] {1000 - 4, 2000 + 10, 30}, true);
        assertThat(z.alpha()).isCloseTo(Math.PI / 2, within(1e-12));
        assertThat(z.toWorld(0, 0, 3)).containsExactly(new double[] {1000, 2000, 33}, within(1e-9));
        // a model in millimetres
        Placement mm = Placement.fromTwoPoints(new double[] {0, 0, 0}, new double[] {10_000, 0, 0},
                new double[] {0, 0, 0}, new double[] {10, 0, 0}, false);
        assertThat(mm.scale()).isCloseTo(0.001, within(1e-15));
    }

    @Test
    void savedBesideTheModelAndReadBack() throws IOException {
        Path model = dir.resolve("floor.glb");
        Files.writeString(model, "x");
        assertThat(Placement.load(model)).isNull();
        Placement p = new Placement(0.3, 0.0254, 297_123.456789, 5_039_511.305123, 31.5, true);
        p.save(model);
        assertThat(Placement.fileFor(model)).hasFileName("floor.glb.placement").exists();
        assertThat(Placement.load(model)).isEqualTo(p);
        Files.writeString(Placement.fileFor(model), "format=indoorar-placement-1\nscale=abc\n");
        assertThatThrownBy(() -> Placement.load(model)).hasMessageContaining("floor.glb.placement");
    }

    @Test
    void coincidentPointsAreRejected() {
        assertThatThrownBy(() -> Placement.fromTwoPoints(new double[] {1, 0, 1}, new double[] {1, 5, 1},
                new double[] {0, 0, 0}, new double[] {1, 1, 0}, false)).hasMessageContaining("differ horizontally");
    }
}
