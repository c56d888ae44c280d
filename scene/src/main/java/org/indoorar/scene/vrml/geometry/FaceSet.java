package org.indoorar.scene.vrml.geometry;

/**
 * Polygons in VRML's IndexedFaceSet form, with coordinates already in the output frame (site-local
 * metres, double), ready for {@link Mesher}. Attribute values are flat arrays; how corners find
 * their value is given by an {@link Binding}.
 *
 * @param coords      x, y, z per point
 * @param coordIndex  polygons separated by -1 (a final -1 is optional)
 * @param normals     x, y, z per normal, or null to generate them
 * @param normalBind  how corners find their normal
 * @param colors      r, g, b per colour, or null
 * @param colorBind   how corners find their colour
 * @param texcoords   s, t per texture coordinate (VRML convention, t up), or null
 * @param texBind     how corners find their texture coordinate
 * @param ccw         true when polygons are counter-clockwise seen from the front
 * @param convex      true when every polygon is convex (a fan is enough)
 * @param creaseAngle radians: generated normals are smoothed between faces meeting at a smaller angle
 */
public record FaceSet(double[] coords, int[] coordIndex, double[] normals, Binding normalBind, double[] colors,
               Binding colorBind, double[] texcoords, Binding texBind, boolean ccw, boolean convex,
               double creaseAngle) {

    /**
     * How a corner finds its attribute value.
     *
     * @param perVertex true: one value per corner; false: one per face
     * @param index     the attribute's own index list (corner-aligned with -1s when per vertex, one
     *                  per face otherwise), or null to use coordIndex (per vertex) or the face
     *                  number (per face)
     */
    public record Binding(boolean perVertex, int[] index) {
        /** One value per corner, found through coordIndex. */
        public static final Binding BY_COORD = new Binding(true, null);
        /** One value per face, in face order. */
        public static final Binding BY_FACE = new Binding(false, null);
    }
}
