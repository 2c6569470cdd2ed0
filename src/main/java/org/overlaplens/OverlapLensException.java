package org.overlaplens;

/**
 * The one error type the product lets escape: its message is a complete, one-line statement for the
 * user, naming the file (when there is one) and what is wrong with it. Everything else is a bug.
 */
public class OverlapLensException extends RuntimeException {

	private static final long serialVersionUID = 1L;

	public OverlapLensException(final String message) {
		super(message);
	}

	public OverlapLensException(final String message, final Throwable cause) {
		super(message, cause);
	}

	/** "FILE: message" - the form every input error takes. */
	public static OverlapLensException inFile(final Object file, final String message) {
		return new OverlapLensException(file + ": " + message);
	}

	/** "FILE:LINE: message" - for text formats where the line is known. */
	public static OverlapLensException atLine(final Object file, final int line, final String message) {
		return new OverlapLensException(file + ":" + line + ": " + message);
	}
}
