/**
 * The record pane: the picked element's facility record (room, documents, task instructions,
 * inspections, defects), with the inspector's notes and defects saved to the database at once.
 * Swing and the data module only; the database is read and written on a worker.
 */
package org.indoorar.app.ui.record;
