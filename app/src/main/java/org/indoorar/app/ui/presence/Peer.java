package org.indoorar.app.ui.presence;

import java.time.OffsetDateTime;
import java.util.Objects;

import org.indoorar.app.ui.map.OtherUser;
import org.indoorar.common.geom.Vec3;

/**
 * Another user on the database, as last reported (immutable).
 *
 * @param key        the user's key in the database (name and session)
 * @param name       the name to show
 * @param session    the window's session id (the key itself for reports without one)
 * @param world      where the user's camera is, world metres (E, N, H)
 * @param headingDeg the direction the camera looks, degrees clockwise from north (NaN looking straight up or down)
 * @param at         when the position was reported
 */
public record Peer(String key, String name, String session, Vec3 world, double headingDeg, OffsetDateTime at) {

    public Peer {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(session, "session");
        Objects.requireNonNull(world, "world");
        Objects.requireNonNull(at, "at");
    }

    /** The user as the map shows it. */
    public OtherUser toMapUser() {
        return new OtherUser(name, world, headingDeg);
    }
}
