package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;

class ProgressTest {

    @Test
    void onATerminalUpdatesOverwriteEachOtherAndEndWithOneNewline() {
        StringWriter s = new StringWriter();
        Progress p = new Progress(new PrintWriter(s), true);
        p.update("frame 10  TRACKING");
        p.update("frame 20  HOLD");
        p.done();
        p.done();
        assertThat(s.toString()).isEqualTo("\rframe 10  TRACKING\rframe 20  HOLD    " + System.lineSeparator());
    }

    @Test
    void inALogEachUpdateIsALineOfItsOwn() {
        StringWriter s = new StringWriter();
        Progress p = new Progress(new PrintWriter(s), false);
        p.update("rendered 10/30 frames");
        p.update("rendered 20/30 frames");
        p.done();
        String nl = System.lineSeparator();
        assertThat(s.toString()).isEqualTo("rendered 10/30 frames" + nl + "rendered 20/30 frames" + nl).doesNotContain("\r");
    }
}
