package org.indoorar.app.cli;

/**
 * Marks a tool that draws with OpenGL (jME over LWJGL and GLFW), which needs a display: an X
 * server, or Xvfb on a headless machine ({@code xvfb-run -a}).
 *
 * <p>Every other tool runs with {@code java.awt.headless=true}: they draw only offscreen with
 * Java2D (maps, images), which needs no display, while AWT that finds a {@code DISPLAY} it cannot
 * reach fails on the first drawing call. An OpenGL tool leaves AWT as the JVM found it, so that a
 * tool showing a window later (the desktop application, a Swing canvas around jME) keeps working.
 * See {@link IndoorArCli}.
 */
public interface OpenGlCommand {
}
