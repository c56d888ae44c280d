package org.indoorar.scene.graph;

import static net.bytebuddy.matcher.ElementMatchers.isMethod;
import static net.bytebuddy.matcher.ElementMatchers.isPublic;
import static net.bytebuddy.matcher.ElementMatchers.isStatic;
import static net.bytebuddy.matcher.ElementMatchers.isAbstract;
import static net.bytebuddy.matcher.ElementMatchers.named;
import static net.bytebuddy.matcher.ElementMatchers.nameStartsWith;
import static net.bytebuddy.matcher.ElementMatchers.namedOneOf;
import static net.bytebuddy.matcher.ElementMatchers.not;

import com.jme3.scene.Spatial;
import java.lang.instrument.Instrumentation;
import net.bytebuddy.agent.ByteBuddyAgent;
import net.bytebuddy.agent.builder.AgentBuilder;
import net.bytebuddy.asm.Advice;
import net.bytebuddy.description.method.MethodDescription;
import net.bytebuddy.matcher.ElementMatcher;

/**
 * Weaves {@link RenderThreadWarden#check} into the changing methods of jME's {@code Spatial},
 * {@code Node} and {@code Geometry} (jME 3.8 has no hooks of its own): the receiver and every
 * Spatial argument are checked on entry, so attaching a child to an attached node, moving or
 * restyling an attached Spatial, or detaching one, off its render thread, throws. Installed once per
 * JVM, through a Java agent attached at run time (classes already loaded are retransformed).
 */
final class RenderThreadWardenAgent {

    /** Public {@code set*, add*, remove*, attach*, detach*}, swapChildren and forceRefresh, less what jME itself calls while rendering. */
    static final ElementMatcher<MethodDescription> CHANGES = isMethod().and(isPublic()).and(not(isStatic()))
            .and(not(isAbstract()))
            .and(nameStartsWith("set").or(nameStartsWith("add")).or(nameStartsWith("remove"))
                    .or(nameStartsWith("attach")).or(nameStartsWith("detach")).or(named("swapChildren"))
                    .or(named("forceRefresh")))
            .and(not(namedOneOf("setLastFrustumIntersection", "setDirtyMorph", "setKey", "setName")));

    private static boolean installed;

    private RenderThreadWardenAgent() {
    }

    /** Weaves the checks in (once; later calls do nothing). */
    static synchronized void install() {
        if (installed) {
            return;
        }
        Instrumentation inst = ByteBuddyAgent.install();
        new AgentBuilder.Default()
                .disableClassFormatChanges()
                .with(AgentBuilder.RedefinitionStrategy.RETRANSFORMATION)
                .with(AgentBuilder.Listener.StreamWriting.toSystemError().withErrorsOnly())
                .type(namedOneOf("com.jme3.scene.Spatial", "com.jme3.scene.Node", "com.jme3.scene.Geometry"))
                .transform((builder, type, loader, module, domain) -> builder.visit(Advice.to(Check.class).on(CHANGES)))
                .installOn(inst);
        installed = true;
        // Make sure the weaving took: a root guarded here, changed on another thread, must throw.
        Spatial probe = new com.jme3.scene.Node("warden-probe");
        RenderThreadWarden.guard(probe);
        boolean[] thrown = {false};
        Thread changer = new Thread(() -> {
            try {
                probe.setLocalTranslation(1, 2, 3);
            } catch (IllegalThreadStateException expected) {
                thrown[0] = true;
            }
        }, "warden-probe");
        changer.start();
        try {
            changer.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        } finally {
            RenderThreadWarden.release(probe);
            RenderThreadWarden.takeViolation();
        }
        if (!thrown[0]) {
            throw new IllegalStateException("the render-thread warden's check was not woven into jME's Spatial");
        }
    }

    /** The advice woven in (inlined into jME's methods). */
    static final class Check {
        private Check() {
        }

        @Advice.OnMethodEnter
        static void enter(@Advice.This Object self, @Advice.AllArguments Object[] args) {
            RenderThreadWarden.check((Spatial) self);
            for (Object a : args) {
                if (a instanceof Spatial s) {
                    RenderThreadWarden.check(s);
                }
            }
        }
    }
}
