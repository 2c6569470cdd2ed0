package org.overlaplens.testmontage;

/**
 * Reads a fuzzer's bytes as a sequence of bounded choices, one byte (or two) per choice; once the bytes
 * run out every choice is its lower bound. Simpler than Jazzer's FuzzedDataProvider, and a seed input can
 * be written by hand: byte b chooses lo + b mod (hi - lo + 1).
 */
final class FuzzChoices {

	private final byte[] data;
	private int at;

	FuzzChoices(final byte[] data) {
		this.data = data;
	}

	/** An int in [lo, hi]; one byte when the range has at most 256 values, else two (big-endian). */
	int pick(final int lo, final int hi) {
		final long span = (long) hi - lo + 1;
		if (span <= 1) return lo;
		long v = next();
		if (span > 256) v = (v << 8) | next();
		return (int) (lo + v % span);
	}

	boolean flag() {
		return (next() & 1) != 0;
	}

	<T> T oneOf(final T[] values) {
		return values[pick(0, values.length - 1)];
	}

	private int next() {
		return at < data.length ? data[at++] & 0xFF : 0;
	}
}
