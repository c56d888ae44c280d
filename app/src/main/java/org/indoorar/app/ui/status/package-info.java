/** The tracking status bar: mode, tracker state, markers in view, predicted error, frame rate, latency. */
package org.indoorar.app.ui.status;
