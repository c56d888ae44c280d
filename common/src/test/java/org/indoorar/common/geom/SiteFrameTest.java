package org.indoorar.common.geom;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class SiteFrameTest {

    private final SiteFrame site = new SiteFrame(297_123.456, 5_039_511.305, 31.25);

    @Test
    void yUpAxesAreEastUpSouth() {
        Vec3 w = new Vec3(297_124.456, 5_039_513.305, 34.25); // 1 m east, 2 m north, 3 m up
        assertThat(site.worldToYUp(w).distance(new Vec3(1, 3, -2))).isLessThan(1e-9);
        assertThat(site.worldToSite(w).distance(new Vec3(1, 2, 3))).isLessThan(1e-9);
        double[] out = new double[4];
        site.worldToYUp(w.x(), w.y(), w.z(), out, 1);
        assertThat(new Vec3(out[1], out[2], out[3])).isEqualTo(site.worldToYUp(w));
        assertThat(out[0]).isZero();
    }

    @Test
    void roundTripsKeepMicrometresAtFiveMillionMetres() {
        for (double d = -2000; d <= 2000; d += 0.123457) {
            Vec3 w = new Vec3(site.easting() + d, site.northing() - d, site.height() + d / 10);
            Vec3 y = site.worldToYUp(w);
            // what a renderer holds: floats of the small site-local values
            Vec3 back = site.yUpToWorld((float) y.x(), (float) y.y(), (float) y.z());
            assertThat(back.distance(w)).isLessThan(1.5e-4); // float of <= 2 km: 0.12 mm
            assertThat(site.yUpToWorld(y).distance(w)).isLessThan(1e-9);
            assertThat(site.siteToWorld(site.worldToSite(w)).distance(w)).isLessThan(1e-9);
        }
    }

    @Test
    void directionsIgnoreTheOrigin() {
        Vec3 north = new Vec3(0, 1, 0);
        assertThat(SiteFrame.siteToYUp(north)).isEqualTo(new Vec3(0, 0, -1));
        assertThat(SiteFrame.yUpToSite(0, 0, -1)).isEqualTo(north);
    }

    @Test
    void originMustBeFinite() {
        assertThatThrownBy(() -> new SiteFrame(Double.NaN, 0, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThat(SiteFrame.at(site.origin())).isEqualTo(site);
        assertThat(SiteFrame.identity().worldToSite(new Vec3(5, 6, 7))).isEqualTo(new Vec3(5, 6, 7));
    }
}
