package org.indoorar.config.library;

import org.indoorar.common.error.InputException;
import java.util.List;
import java.util.stream.Collectors;

/**
 * A marker library file could not be read or written. Carries every problem found, each with its
 * file, line, column and marker; the message lists them one per line.
 */
public class MarkerLibraryException extends InputException {
    private static final long serialVersionUID = 1L;

    private final transient List<Problem> problems;

    public MarkerLibraryException(List<Problem> problems) {
        super(problems.stream().map(Problem::toString).collect(Collectors.joining(System.lineSeparator())),
                first(problems).file(), first(problems).line(), first(problems).column(), first(problems).message(), null);
        this.problems = List.copyOf(problems);
    }

    public MarkerLibraryException(Problem problem, Throwable cause) {
        super(problem.toString(), problem.file(), problem.line(), problem.column(), problem.message(), cause);
        this.problems = List.of(problem);
    }

    private static Problem first(List<Problem> problems) {
        if (problems.isEmpty()) {
            throw new IllegalArgumentException("a marker library error needs at least one problem");
        }
        return problems.get(0);
    }

    /** The problems, in file order; never empty. */
    public List<Problem> problems() {
        return problems;
    }
}
