/**
 * AR mode, without Swing: the campus as a jME scene ({@link org.indoorar.app.ar.CampusScene}), the AR
 * view that draws the newest tracked frame's video behind it with the virtual camera at the tracked
 * pose ({@link org.indoorar.app.ar.ArView}), the tracking session feeding it on its own thread
 * ({@link org.indoorar.app.ar.ArSession}), and AR mode recorded offscreen
 * ({@link org.indoorar.app.ar.ArRecorder}). The window's AR mode and {@code indoorar ar} run this code.
 */
package org.indoorar.app.ar;
