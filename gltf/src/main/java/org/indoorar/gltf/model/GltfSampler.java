package org.indoorar.gltf.model;

/**
 * A glTF sampler (OpenGL enums; 0 where the file gives none).
 *
 * @param magFilter 9728 nearest or 9729 linear
 * @param minFilter 9728, 9729 or one of the mipmap filters 9984 .. 9987
 * @param wrapS     33071 clamp, 33648 mirrored repeat, 10497 repeat
 * @param wrapT     as wrapS
 * @param at        where it is in the JSON chunk
 */
public record GltfSampler(int magFilter, int minFilter, int wrapS, int wrapT, JsonPosition at) {

    public static final int NEAREST = 9728;
    public static final int LINEAR = 9729;
    public static final int LINEAR_MIPMAP_LINEAR = 9987;
    public static final int CLAMP_TO_EDGE = 33071;
    public static final int MIRRORED_REPEAT = 33648;
    public static final int REPEAT = 10497;
}
