package org.indoorar.app.cli;

import ch.qos.logback.classic.Level;
import ch.qos.logback.classic.LoggerContext;
import org.slf4j.ILoggerFactory;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.slf4j.bridge.SLF4JBridgeHandler;

/**
 * The tools' logging: one log on stderr, through SLF4J and Logback (configured by
 * {@code logback.xml}), warnings and errors only unless {@code --verbose} is given.
 *
 * <p>jMonkeyEngine and LWJGL log through {@code java.util.logging}, whose default console handler
 * would print their INFO records (engine version, OpenGL renderer) on every render, in a format of
 * its own. {@link #init()} replaces that handler with SLF4J's bridge, so those records obey the
 * same levels as IndoorAR's own log; real warnings and errors still show.
 */
public final class Logging {

    /** The logger whose "Cannot find loader" warnings (audio loaders we do not ship) are muted. */
    static final String JME_ASSET_CONFIG = "com.jme3.asset.AssetConfig";

    private Logging() {
    }

    /** Routes {@code java.util.logging} into SLF4J; idempotent. */
    public static synchronized void init() {
        if (!SLF4JBridgeHandler.isInstalled()) {
            SLF4JBridgeHandler.removeHandlersForRootLogger();
            SLF4JBridgeHandler.install();
        }
    }

    /**
     * Sets the log's levels for one run of a tool: INFO when {@code verbose}, else the default
     * (WARN, or the level given with {@code -Dindoorar.log} or {@code INDOORAR_LOG}, which wins over
     * {@code --verbose} too). jME's "Cannot find loader" warnings for audio loaders (the application
     * has no audio) show only at INFO and below.
     */
    public static synchronized void apply(boolean verbose) {
        ILoggerFactory factory = LoggerFactory.getILoggerFactory();
        if (!(factory instanceof LoggerContext context)) {
            return; // another SLF4J binding: leave its configuration alone
        }
        String chosen = System.getProperty("indoorar.log", System.getenv("INDOORAR_LOG"));
        Level level = chosen != null ? Level.toLevel(chosen, Level.WARN) : verbose ? Level.INFO : Level.WARN;
        context.getLogger(Logger.ROOT_LOGGER_NAME).setLevel(level);
        context.getLogger(JME_ASSET_CONFIG).setLevel(level.isGreaterOrEqual(Level.WARN) ? Level.ERROR : level);
    }
}
