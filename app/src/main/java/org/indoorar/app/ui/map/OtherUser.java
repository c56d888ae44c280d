package org.indoorar.app.ui.map;

import java.util.Objects;
import org.indoorar.common.geom.Vec3;

/**
 * Another inspector on the map (issue 14, several users): a name, where they are (world metres)
 * and which way they face (degrees clockwise from north, NaN when unknown). The window reads them
 * from the shared database's latest positions on a worker and hands them to
 * {@link MapPane#setOthers}.
 */
public record OtherUser(String name, Vec3 world, double headingDeg) {

    public OtherUser {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(world, "world");
    }
}
