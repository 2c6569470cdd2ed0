package org.overlaplens.testmontage;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

/**
 * Replays EstimateFuzzTest inputs outside JUnit and prints what estimate did with each, keeping the
 * montage for a look: {@code java -cp ... org.overlaplens.testmontage.EstimateFuzzReplay OUT_DIR FILE|HEX...}.
 */
public final class EstimateFuzzReplay {

	private EstimateFuzzReplay() {}

	public static void main(final String[] args) throws Exception {
		final Path out = Paths.get(args[0]);
		for (int i = 1; i < args.length; i++) {
			final Path f = Paths.get(args[i]);
			final byte[] data = Files.isRegularFile(f) ? Files.readAllBytes(f) : unhex(args[i]);
			final Path dir = out.resolve("input-" + i);
			final MontageRenderer.Options o = EstimateFuzzTest.options(new FuzzChoices(data));
			final RenderedMontage m = MontageRenderer.render(o, dir.resolve("montage"));
			final Accuracy.Run r = Accuracy.estimate(m.project, dir.resolve("out"), 1, "--debug");
			System.out.printf("%s: %d tiles of %d x %d px, %d-bit, K=%.3g, centre=(%.0f, %.0f), offsets %.0f px off, " +
				"%d defects, duplicate %s -> exit %d%n%s%n", args[i], o.columns * o.rows, o.tileWidth, o.tileHeight, o.bitDepth,
				m.k, m.centerX, m.centerY, o.offsetError, o.worldDefects.size() + o.tileDefects.values().stream().mapToInt(
					java.util.List::size).sum(), o.duplicateOf == null ? "none" : java.util.Arrays.toString(o.duplicateOf), r.rc,
				r.err.trim());
		}
	}

	private static byte[] unhex(final String s) {
		final byte[] b = new byte[s.length() / 2];
		for (int i = 0; i < b.length; i++) b[i] = (byte) Integer.parseInt(s.substring(2 * i, 2 * i + 2), 16);
		return b;
	}
}
