package org.indoorar.config.library;

import java.util.List;
import java.util.stream.Collectors;

/**
 * A marker library file could not be read or written. Carries every problem found, each with its
 * file, line, column and marker; the message lists them one per line.
 */
public class MarkerLibraryException extends Exception {
    private static final long serialVersionUID = 1L;

    private final transient List<Problem> problems;

    public MarkerLibraryException(List<Problem> problems) {
        super(problems.stream().map(Problem::toString).collect(Collectors.joining(System.lineSeparator())));
        this.problems = List.copyOf(problems);
    }

    public MarkerLibraryException(Problem problem, Throwable cause) {
        super(problem.toString(), cause);
        this.problems = List.of(problem);
    }

    /** The problems, in file order; never empty. */
    public List<Problem> problems() {
        return problems;
    }
}
