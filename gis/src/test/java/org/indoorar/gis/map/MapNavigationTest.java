package org.indoorar.gis.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class MapNavigationTest {

    @Test
    void followingKeepsTheUserCentredUntilTheMapIsDragged() {
        MapNavigation n = MapNavigation.of(new MapView(298_500, 5_039_500, 0.5, 0, 800, 600))
                .following(true, MapOrientation.HEADING_UP)
                .withUser(new UserLocation(298_520.5, 5_039_480.25, 30));
        assertThat(n.view().centreX()).isEqualTo(298_520.5);
        assertThat(n.view().centreY()).isEqualTo(5_039_480.25);
        assertThat(n.view().rotationDeg()).isEqualTo(30.0);
        n = n.zoomed(2, 10, 10); // zooms about the user while following
        assertThat(n.view().metresPerPixel()).isEqualTo(0.25);
        assertThat(n.view().centreX()).isCloseTo(298_520.5, within(1e-9));
        n = n.withUser(new UserLocation(298_530, 5_039_490, 90));
        assertThat(n.view().centreX()).isEqualTo(298_530.0);
        assertThat(n.view().rotationDeg()).isEqualTo(90.0);

        MapNavigation dragged = n.dragged(40, 0);
        assertThat(dragged.follow()).isFalse();
        var userOnScreen = dragged.view().toScreen(298_530, 5_039_490);
        assertThat(userOnScreen.x).isCloseTo(440, within(1e-9));
        MapNavigation moved = dragged.withUser(new UserLocation(298_600, 5_039_600, 0));
        assertThat(moved.view()).isEqualTo(dragged.view()); // not following: the view stays
        assertThat(moved.user().x()).isEqualTo(298_600.0);
        MapNavigation back = moved.following(true, MapOrientation.NORTH_UP);
        assertThat(back.view().centreX()).isEqualTo(298_600.0);
        assertThat(back.view().rotationDeg()).isZero();
        assertThat(back.resized(400, 300).view().width()).isEqualTo(400);
    }
}
