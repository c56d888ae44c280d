package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.util.logging.Level;
import java.util.logging.Logger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** java.util.logging (jME, LWJGL) obeys the tools' levels: errors and warnings show, INFO with --verbose. */
class LoggingTest {

    @BeforeEach
    void noLevelChosenFromOutside() {
        assumeTrue(System.getenv("INDOORAR_LOG") == null && System.getProperty("indoorar.log") == null,
                "a level given with INDOORAR_LOG or -Dindoorar.log overrides the defaults tested here");
    }

    @AfterEach
    void backToTheDefault() {
        Logging.apply(false);
    }

    @Test
    void realErrorsAndWarningsShowInfoOnlyWhenVerbose() {
        IndoorArCli.create();
        Logging.apply(false);
        Logger renderer = Logger.getLogger("com.jme3.system.lwjgl.LwjglWindow");
        assertThat(renderer.isLoggable(Level.SEVERE)).isTrue();
        assertThat(renderer.isLoggable(Level.WARNING)).isTrue();
        assertThat(renderer.isLoggable(Level.INFO)).isFalse();
        Logging.apply(true);
        assertThat(renderer.isLoggable(Level.INFO)).isTrue();
    }

    @Test
    void onlyJmesMissingLoaderWarningsAreMutedAndOnlyByDefault() {
        IndoorArCli.create();
        Logging.apply(false);
        Logger assetConfig = Logger.getLogger(Logging.JME_ASSET_CONFIG);
        assertThat(assetConfig.isLoggable(Level.WARNING)).isFalse();
        assertThat(assetConfig.isLoggable(Level.SEVERE)).isTrue();
        assertThat(Logger.getLogger("com.jme3.asset.DesktopAssetManager").isLoggable(Level.WARNING)).isTrue();
        Logging.apply(true);
        assertThat(assetConfig.isLoggable(Level.WARNING)).isTrue();
    }
}
