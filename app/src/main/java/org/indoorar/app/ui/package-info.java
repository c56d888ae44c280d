/**
 * The desktop application's Swing side (its panels come with the application); for now the
 * event-thread rule every panel follows ({@link org.indoorar.app.ui.EventThread}).
 */
package org.indoorar.app.ui;
