package org.overlaplens.trakem2real;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;

import org.overlaplens.cli.Main;

/**
 * The montage the real-TrakEM2 tests share, made once per test JVM through the command line: a synthetic 2x2 of
 * 512 px tiles at 20% overlap (K = 3e-7, about 8 px at the corners; offsets written up to 3 px off), and its
 * estimate. Tests copy what TrakEM2 would write beside; opening these in TrakEM2 adds only its mipmaps folders.
 */
final class SharedMontage {

	private SharedMontage() {}

	private static Path root;

	/** The folder holding montage/ (synth's output) and lens/ (estimate's). */
	static synchronized Path get() throws IOException {
		if (root != null) return root;
		final Path dir = Files.createTempDirectory("overlaplens-trakem2real");
		Runtime.getRuntime().addShutdownHook(new Thread(() -> delete(dir)));
		cli("synth", "--out=" + dir.resolve("montage"), "--tile=512", "--layout=2x2", "--overlap=0.2", "--k=3e-7",
			"--offset-error=3", "--threads=2");
		cli("estimate", "--out=" + dir.resolve("lens"), "--threads=2", dir.resolve("montage").resolve("project.xml")
			.toString());
		root = dir;
		return root;
	}

	static Path project() throws IOException {
		return get().resolve("montage").resolve("project.xml");
	}

	static Path lens() throws IOException {
		return get().resolve("lens");
	}

	/** Runs the command line in this JVM; fails the test on a non-zero status. */
	static void cli(final String... args) {
		final StringWriter out = new StringWriter(), err = new StringWriter();
		final int status = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
		assertEquals(0, status, String.join(" ", args) + ": " + out + err);
	}

	private static void delete(final Path dir) {
		try (Stream<Path> all = Files.walk(dir)) {
			all.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
		}
		catch (final IOException e) {
			// a temporary folder left behind
		}
	}
}
