/**
 * Navigation behaviours (orbit, fly, drive) behind one interface
 * ({@link org.indoorar.scene.nav.Navigation}), made by {@link org.indoorar.scene.nav.Navigations}
 * from the user's choice, and the AppState that feeds them keyboard and mouse input. Units: metres
 * and radians, jME site coordinates, y up.
 */
package org.indoorar.scene.nav;
