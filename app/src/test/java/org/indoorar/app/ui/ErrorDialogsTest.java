package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.concurrent.CompletionException;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What the error dialogs say: a bad file names its line, through the wrappers of the workers. */
class ErrorDialogsTest {

    @Test
    void aBadCampusFileNamesItsLine(@TempDir Path tmp) throws Exception {
        java.nio.file.Files.writeString(tmp.resolve(Campus.FILE), "name=x\nmodels=missing.glb\nlibrary=l.xml\n");
        InputException e = org.assertj.core.api.Assertions.catchThrowableOfType(InputException.class,
                () -> Campus.open(tmp));
        String said = ErrorDialogs.message(new CompletionException(e));
        assertThat(said).isEqualTo(e.getMessage()).contains(Campus.FILE).contains(":2");
    }

    @Test
    void aBugIsSaidToBeOne() {
        assertThat(ErrorDialogs.message(new CompletionException(new NullPointerException("x"))))
                .startsWith("internal error: java.lang.NullPointerException: x").contains("bug");
        assertThat(ErrorDialogs.message(new java.io.IOException("disk full"))).isEqualTo("cannot read or write: disk full");
    }

    @Test
    void longMessagesAreWrapped() {
        String w = ErrorDialogs.wrap("word ".repeat(60).strip());
        assertThat(w.lines()).allMatch(l -> l.length() <= 95);
        assertThat(w.replace('\n', ' ')).isEqualTo("word ".repeat(60).strip());
    }
}
