/**
 * Several users on one facility database: each window publishes where its camera is and sees where
 * the others are ({@link org.indoorar.app.ui.presence.Presence}). Database calls on the presence's
 * own worker, listeners on the event thread; no jME here (the figures in the 3D view are
 * {@code app.ar.UserFigures}).
 */
package org.indoorar.app.ui.presence;
