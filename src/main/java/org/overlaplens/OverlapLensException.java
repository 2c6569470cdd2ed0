package org.overlaplens;

/**
 * The one error type the product lets escape: its message is a complete, one-line statement for the
 * user, naming the file (when there is one) and what is wrong with it. Everything else is a bug.
 * Its {@link Kind} says what went wrong, for callers that handle some errors differently (a pipeline
 * names the input file for a data problem but passes an option error on as it is); the message is
 * for the user only and is never parsed.
 */
public class OverlapLensException extends RuntimeException {

	private static final long serialVersionUID = 1L;

	/** What kind of problem stopped the run. */
	public enum Kind {
		/** An option's value is wrong or options contradict each other; the message names the option. */
		BAD_OPTION,
		/** An input (a file, the matches, the tiles) cannot give a result: the default. */
		BAD_INPUT,
		/** An iterative fit did not converge (the data may be too weak to pin the model). */
		NOT_CONVERGED,
		/** The user stopped the run (Fiji's cancel); nothing was written. */
		CANCELLED
	}

	private final Kind kind;

	/** A {@link Kind#BAD_INPUT} error. */
	public OverlapLensException(final String message) {
		this(Kind.BAD_INPUT, message);
	}

	/** A {@link Kind#BAD_INPUT} error. */
	public OverlapLensException(final String message, final Throwable cause) {
		this(Kind.BAD_INPUT, message, cause);
	}

	public OverlapLensException(final Kind kind, final String message) {
		super(message);
		this.kind = kind;
	}

	public OverlapLensException(final Kind kind, final String message, final Throwable cause) {
		super(message, cause);
		this.kind = kind;
	}

	public Kind kind() {
		return kind;
	}

	/** An error of an option ({@link Kind#BAD_OPTION}); the message starts with the option's name. */
	public static OverlapLensException badOption(final String message) {
		return new OverlapLensException(Kind.BAD_OPTION, message);
	}

	/** "FILE: message" - the form every input error takes. */
	public static OverlapLensException inFile(final Object file, final String message) {
		return inFile(Kind.BAD_INPUT, file, message);
	}

	/** "FILE: message" of the given kind (e.g. a fit's error, now naming the file its data came from). */
	public static OverlapLensException inFile(final Kind kind, final Object file, final String message) {
		return new OverlapLensException(kind, file + ": " + message);
	}

	/** "FILE:LINE: message" - for text formats where the line is known. */
	public static OverlapLensException atLine(final Object file, final int line, final String message) {
		return new OverlapLensException(file + ":" + line + ": " + message);
	}
}
