package org.indoorar.scene.graph;

import org.junit.jupiter.api.extension.AfterEachCallback;
import org.junit.jupiter.api.extension.BeforeAllCallback;
import org.junit.jupiter.api.extension.ExtensionContext;

/**
 * Every test of the scene module runs with the render-thread warden on (registered for all of them
 * through JUnit's extension auto-detection, see junit-platform.properties): jME's scene graph is
 * woven with {@link RenderThreadWarden}'s check, and a test during which an attached scene graph
 * was changed off its render thread fails, even when the offending thread swallowed the exception.
 * A test that provokes a violation on purpose takes it with {@link RenderThreadWarden#takeViolation}.
 */
public final class RenderThreadWardenExtension implements BeforeAllCallback, AfterEachCallback {

    @Override
    public void beforeAll(ExtensionContext context) {
        RenderThreadWardenAgent.install();
        RenderThreadWarden.takeViolation();
    }

    @Override
    public void afterEach(ExtensionContext context) {
        IllegalThreadStateException v = RenderThreadWarden.takeViolation();
        if (v != null) {
            throw new AssertionError("the render-thread warden saw an attached scene graph changed off its render "
                    + "thread: " + v.getMessage(), v);
        }
    }
}
