package org.indoorar.tracking;

/**
 * Loads OpenCV's native library (shipped inside the org.openpnp:opencv jar) once per JVM.
 * Every class of this module that touches OpenCV calls {@link #load()} first; it is cheap after the
 * first call and safe from any thread.
 */
public final class OpenCvNatives {
    private static volatile boolean loaded;

    private OpenCvNatives() {
    }

    public static void load() {
        if (loaded) {
            return;
        }
        synchronized (OpenCvNatives.class) {
            if (!loaded) {
                nu.pattern.OpenCV.loadLocally();
                loaded = true;
            }
        }
    }
}
