package org.indoorar.scene.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.math.Vector3f;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gltf.Origin;
import org.junit.jupiter.api.Test;

class SiteFrameTest {

    private final JmeSiteFrame site = new JmeSiteFrame(297_123.456, 5_039_511.305, 31.25);

    @Test
    void axesFollowTheDesignNotes() {
        // East -> +x, up -> +y, north -> -z.
        assertThat(site.worldToJme(new Vec3(297_124.456, 5_039_511.305, 31.25))).isEqualTo(new Vector3f(1, 0, 0));
        assertThat(site.worldToJme(new Vec3(297_123.456, 5_039_511.305, 33.25))).isEqualTo(new Vector3f(0, 2, 0));
        assertThat(site.worldToJme(new Vec3(297_123.456, 5_039_514.305, 31.25))).isEqualTo(new Vector3f(0, 0, -3));
        assertThat(JmeSiteFrame.worldDirectionToJme(new Vec3(0, 1, 0))).isEqualTo(new Vector3f(0, 0, -1));
        assertThat(JmeSiteFrame.jmeDirectionToWorld(new Vector3f(0, 0, -1))).isEqualTo(new Vec3(0, 1, 0));
    }

    @Test
    void worldRoundTripKeepsMillimetresAtFiveMillionMetres() {
        // A float of the raw northing would be off by up to 0.25 m; through the site frame the
        // round trip keeps well under a millimetre for site-local distances up to a kilometre.
        for (double d : new double[] {0.0004, 1.2345, 123.4567, 987.6543}) {
            Vec3 w = new Vec3(site.easting() + d, site.northing() - d, site.height() + d / 10);
            Vec3 back = site.jmeToWorld(site.worldToJme(w));
            assertThat(back.x()).isCloseTo(w.x(), within(1e-4));
            assertThat(back.y()).isCloseTo(w.y(), within(1e-4));
            assertThat(back.z()).isCloseTo(w.z(), within(1e-4));
        }
        float raw = (float) 5_039_511.305;
        assertThat(Math.abs(raw - 5_039_511.305)).isGreaterThan(0.01);
    }

    @Test
    void siteIsWorldMinusOriginInDouble() {
        Vec3 w = new Vec3(297_200.001, 5_039_400.002, 40.003);
        Vec3 s = site.worldToSite(w);
        assertThat(s.x()).isCloseTo(76.545, within(1e-9));
        assertThat(s.y()).isCloseTo(-111.303, within(1e-9));
        assertThat(s.z()).isCloseTo(8.753, within(1e-9));
        assertThat(site.siteToWorld(s)).isEqualTo(w);
        assertThat(site.jmeToWorld(76.545, 8.753, 111.303).y()).isCloseTo(5_039_400.002, within(1e-9));
    }

    @Test
    void agreesWithTheGltfOrigin() {
        Origin o = new Origin(297_123.456, 5_039_511.305, 31.25, "EPSG:32188");
        JmeSiteFrame f = JmeSiteFrame.of(o);
        double[] w = o.toWorld(3, 4, 5);
        Vec3 mine = f.jmeToWorld(3, 4, 5);
        assertThat(mine.x()).isEqualTo(w[0]);
        assertThat(mine.y()).isEqualTo(w[1]);
        assertThat(mine.z()).isEqualTo(w[2]);
        assertThat(f.origin()).isEqualTo(new Vec3(297_123.456, 5_039_511.305, 31.25));
    }

    @Test
    void rejectsNonFiniteOrigin() {
        assertThatThrownBy(() -> new JmeSiteFrame(Double.NaN, 0, 0)).isInstanceOf(IllegalArgumentException.class);
    }
}
