package org.indoorar.scene.vrml.parse;

import org.indoorar.scene.vrml.SourcePos;

/**
 * A field value written {@code IS name} inside a PROTO body: replaced by the instance's value of
 * the interface field {@code name} when the PROTO is expanded.
 *
 * @param name the interface field
 * @param pos  where the IS is
 */
record IsRef(String name, SourcePos pos) {
}
