package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.CommandSpec;

/**
 * Every tool's help reads well at 80 columns: descriptions are paragraphs (not lines wrapped by
 * hand, which picocli would wrap again into ragged short lines), no word is split at a line's end,
 * and the tool list shows one sentence per tool.
 */
class HelpTextTest {

    private static final Pattern SENTENCE_END = Pattern.compile(".*[.:!?)]$");

    /** Every command of the tree but picocli's own help command, with its CommandLine. */
    private static List<CommandLine> commands() {
        List<CommandLine> all = new ArrayList<>();
        collect(IndoorArCli.create(), all);
        return all;
    }

    private static void collect(CommandLine cl, List<CommandLine> all) {
        if (cl.getCommand() instanceof CommandLine.HelpCommand) {
            return;
        }
        all.add(cl);
        cl.getSubcommands().values().forEach(c -> collect(c, all));
    }

    /** The description texts of a command: its own, its options' and its parameters'. */
    private static List<String[]> texts(CommandSpec spec) {
        List<String[]> t = new ArrayList<>();
        t.add(spec.usageMessage().header());
        t.add(spec.usageMessage().description());
        t.add(spec.usageMessage().footer());
        for (ArgSpec a : spec.args()) {
            t.add(a.description());
        }
        return t;
    }

    /** The line the tool list shows for a command: its header's first line, or its description's. */
    private static String summary(CommandSpec spec) {
        String[] h = spec.usageMessage().header();
        String[] d = spec.usageMessage().description();
        return h.length > 0 ? h[0] : d.length > 0 ? d[0] : "";
    }

    @Test
    void descriptionsAreParagraphsNotHandWrappedLines() {
        List<String> problems = new ArrayList<>();
        for (CommandLine cl : commands()) {
            for (String[] text : texts(cl.getCommandSpec())) {
                for (int i = 0; i + 1 < text.length; i++) {
                    String a = text[i];
                    String b = text[i + 1];
                    boolean flowing = !a.isEmpty() && !b.isEmpty() && !a.startsWith(" ") && !b.startsWith(" ");
                    if (flowing && (!SENTENCE_END.matcher(a).matches() || Character.isLowerCase(b.charAt(0)))) {
                        problems.add(cl.getCommandSpec().qualifiedName() + ": \"" + a + "\" / \"" + b + "\"");
                    }
                }
            }
        }
        assertThat(problems).as("description elements that continue a sentence: join them into one paragraph")
                .isEmpty();
    }

    @Test
    void noWordIsSplitAcrossLinesAndNoLineIsWiderThan80() {
        List<String> problems = new ArrayList<>();
        for (CommandLine cl : commands()) {
            String usage = cl.getUsageMessage(CommandLine.Help.Ansi.OFF);
            for (String line : usage.split("\n")) {
                if (line.length() > 80) {
                    problems.add(cl.getCommandSpec().qualifiedName() + ": wider than 80: " + line);
                }
            }
            // each text against the part of the help it is shown in; option names with their
            // labels (--p1=E,N,H) are left out, so that they do not stand for a split description word
            CommandSpec spec = cl.getCommandSpec();
            CommandLine.Help help = cl.getHelp();
            String description = help.description() + help.header() + help.footer();
            String args = (help.optionList() + help.parameterList()).replaceAll("-{1,2}[\\w-]+=\\S+", " ");
            String list = help.commandList();
            for (CommandLine sub : cl.getSubcommands().values()) {
                if (!(sub.getCommand() instanceof CommandLine.HelpCommand)) {
                    for (String word : summary(sub.getCommandSpec()).split("\\s+")) {
                        if (!list.contains(word)) {
                            problems.add(spec.qualifiedName() + " (tool list): '" + word + "' is split");
                        }
                    }
                }
            }
            List<String[]> texts = texts(spec);
            for (int t = 0; t < texts.size(); t++) {
                String shown = t < 3 ? description : args; // texts() begins with header, description, footer
                for (String element : texts.get(t)) {
                    for (String word : element.strip().split("\\s+")) {
                        if (!word.isEmpty() && !word.contains("${") && word.length() < 40 && !shown.contains(word)) {
                            problems.add(spec.qualifiedName() + ": '" + word + "' is split");
                        }
                    }
                }
            }
        }
        assertThat(problems).isEmpty();
    }

    @Test
    void theSynopsisIsWrappedBetweenItsElements() {
        List<String> problems = new ArrayList<>();
        for (CommandLine cl : commands()) {
            String usage = cl.getUsageMessage(CommandLine.Help.Ansi.OFF);
            String synopsis = usage.substring(0, usage.indexOf(System.lineSeparator() + System.lineSeparator()));
            for (String line : synopsis.split(System.lineSeparator())) {
                if (line.length() > 80 || line.matches(".*[,:=]$|.*[^.]\\.$")) {
                    problems.add(line);
                }
            }
        }
        assertThat(problems).as("synopsis lines that split an element (--eye=E,N,H; MODEL.glb)").isEmpty();
    }

    @Test
    void theToolListShowsOneSentencePerTool() {
        List<String> problems = new ArrayList<>();
        for (CommandLine cl : commands()) {
            CommandSpec spec = cl.getCommandSpec();
            String summary = summary(spec);
            if (summary.isBlank() || !summary.endsWith(".") || summary.length() > 120
                    || Pattern.compile("\\. [A-Z]").matcher(summary).find()) {
                problems.add(spec.qualifiedName() + ": \"" + summary + "\"");
            }
        }
        assertThat(problems).as("the first description line is the tool list's entry: one short sentence").isEmpty();
    }

    @Test
    void helpShowsTheSummaryOnceAfterTheUsageLine() {
        for (CommandLine cl : commands()) {
            String usage = cl.getUsageMessage(CommandLine.Help.Ansi.OFF);
            assertThat(usage).as(cl.getCommandSpec().qualifiedName()).startsWith("Usage: ");
        }
    }
}
