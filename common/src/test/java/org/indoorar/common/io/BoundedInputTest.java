package org.indoorar.common.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BoundedInputTest {

    @TempDir
    Path dir;

    @Test
    void aFileWithinTheLimitIsReadWhole() throws Exception {
        Path f = Files.write(dir.resolve("a.xml"), new byte[1000]);
        assertThat(BoundedInput.readAllBytes(f, 1000, "a marker library")).hasSize(1000);
        try (InputStream in = BoundedInput.open(f, 1000, "a marker library")) {
            assertThat(in.readAllBytes()).hasSize(1000);
        }
    }

    @Test
    void aLargerFileIsRefusedBeforeReading() throws Exception {
        Path f = Files.write(dir.resolve("a.xml"), new byte[5000]);
        assertThatThrownBy(() -> BoundedInput.readAllBytes(f, 4096, "a marker library"))
                .isInstanceOf(InputException.class)
                .hasMessage(f + ": is 4.9 KiB (5,000 bytes); a marker library may be at most 4 KiB: is it the right file?");
        assertThatThrownBy(() -> BoundedInput.open(f, 4096, "a marker library")).isInstanceOf(InputException.class);
    }

    @Test
    void anEndlessDeviceIsReadOnlyToTheLimit() {
        Path zero = Path.of("/dev/zero");
        Assumptions.assumeTrue(Files.exists(zero));
        long t0 = System.nanoTime();
        assertThatThrownBy(() -> BoundedInput.readAllBytes(zero, 4 << 20, "a marker library"))
                .isInstanceOf(InputException.class)
                .hasMessage("/dev/zero: holds more than 4 MiB (4,194,304 bytes), the most a marker library may be: "
                        + "is it the right file?");
        assertThatThrownBy(() -> {
            try (InputStream in = BoundedInput.open(zero, 1 << 20, "a camera file")) {
                in.readAllBytes();
            }
        }).isInstanceOf(InputException.class).hasMessageContaining("more than 1 MiB");
        assertThat((System.nanoTime() - t0) / 1e9).isLessThan(10);
    }

    @Test
    void aNamedPipeIsReadThroughItsStream() throws Exception {
        Path fifo = dir.resolve("pipe.xml");
        Process mk = new ProcessBuilder("mkfifo", fifo.toString()).start();
        Assumptions.assumeTrue(mk.waitFor(30, TimeUnit.SECONDS) && mk.exitValue() == 0, "no mkfifo");
        // a writer that sends 3000 bytes into the pipe
        Process writer = new ProcessBuilder("sh", "-c", "head -c 3000 /dev/zero > '" + fifo + "'").start();
        try {
            assertThatThrownBy(() -> BoundedInput.readAllBytes(fifo, 2000, "a marker library"))
                    .isInstanceOf(InputException.class).hasMessageContaining("holds more than 2.0 KiB (2,000 bytes)");
        } finally {
            writer.destroyForcibly().waitFor();
        }
    }

    @Test
    void utf8IsDecodedAndABadByteIsPlaced() throws Exception {
        Path f = Files.write(dir.resolve("t.xml"), "\uFEFFab\ncd".getBytes(StandardCharsets.UTF_8));
        assertThat(BoundedInput.readUtf8(f, 100, "a file")).isEqualTo("ab\ncd");
        byte[] bad = "ab\nc\u00e9".getBytes(StandardCharsets.ISO_8859_1);
        assertThatThrownBy(() -> BoundedInput.decodeUtf8(f, bad))
                .isInstanceOf(InputException.class)
                .hasMessage(f + ":2:2: not UTF-8 text: byte 0xE9 at offset 4")
                .satisfies(e -> assertThat(((InputException) e).line()).isEqualTo(2));
        // a sequence cut off at the end
        assertThatThrownBy(() -> BoundedInput.decodeUtf8(f, new byte[] {'a', (byte) 0xC3}))
                .isInstanceOf(InputException.class).hasMessageContaining("byte 0xC3 at offset 1");
    }

    @Test
    void sizesInWords() {
        assertThat(BoundedInput.human(812)).isEqualTo("812 bytes");
        assertThat(BoundedInput.human(4L << 20)).isEqualTo("4 MiB");
        assertThat(BoundedInput.human(5_500_000_000L)).isEqualTo("5.1 GiB");
    }
}
