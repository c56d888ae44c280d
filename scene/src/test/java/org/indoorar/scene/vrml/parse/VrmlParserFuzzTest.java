package org.indoorar.scene.vrml.parse;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlLimits;
import org.indoorar.scene.vrml.parse.Lexer.Kind;

/**
 * Coverage-guided fuzzing of the VRML lexer and parser: every input ends in a result or a
 * {@link VrmlException} (file:line:column), never in another exception, a stack overflow or a
 * hang. The seeds (small Xj3D scenes, BSD licence, and the hostile cases fixed so far) are in
 * {@code VrmlParserFuzzTestInputs/}; plain {@code mvn verify} replays them, {@code JAZZER_FUZZ=1}
 * fuzzes for {@code maxDuration}.
 */
class VrmlParserFuzzTest {

    /** Small limits, so that no input takes long: the limits themselves are what is tested. */
    static final VrmlLimits LIMITS = new VrmlLimits(200, 20_000, 10, 200_000, 65_536, 1 << 20);

    private static final Path FILE = Path.of("fuzz.wrl");

    @FuzzTest(maxDuration = "60s")
    void lexer(FuzzedDataProvider data) {
        String text = data.consumeRemainingAsString();
        Lexer lex = new Lexer(text, FILE, 0, 1);
        try {
            int tokens = 0;
            while (lex.peek() != Kind.EOF) {
                switch (lex.peek()) {
                    case WORD -> {
                        if (lex.peekNumber()) {
                            try {
                                lex.integer("an integer");
                                continue;
                            } catch (VrmlException notAnInteger) {
                                // a float, or no number at all: read it as such
                            }
                            try {
                                lex.number("a number");
                                continue;
                            } catch (VrmlException notANumber) {
                                // a word that starts like a number
                            }
                        }
                        lex.word("a word");
                    }
                    case STRING -> lex.string("a string");
                    default -> lex.expect(lex.peek(), "a bracket");
                }
                if (++tokens > text.length() + 1) {
                    throw new AssertionError("the lexer gave more tokens than characters: it does not advance");
                }
            }
        } catch (VrmlException expected) {
            checkPlace(expected);
        }
    }

    @FuzzTest(maxDuration = "60s")
    void parser(byte[] input) {
        String text = new String(input, StandardCharsets.UTF_8);
        if (!text.startsWith("#VRML")) {
            text = "#VRML V2.0 utf8\n" + text; // most mutations should get past the header
        }
        try {
            VrmlParser.parse(text, FILE, new NodeBudget(LIMITS));
        } catch (VrmlException expected) {
            checkPlace(expected);
        }
    }

    /** A parse error names the file and a line and column counted from 1. */
    static void checkPlace(VrmlException e) {
        if (e.line() < 1 || e.column() < 1 || !e.getMessage().startsWith(e.file() + ":" + e.line() + ":" + e.column()
                + ": ")) {
            throw new AssertionError("no file:line:column in: " + e.getMessage(), e);
        }
    }
}
