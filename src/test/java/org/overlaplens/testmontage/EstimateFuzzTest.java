package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardOpenOption;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.stream.Stream;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * estimate on tiny random montages of the test renderer (issue 13): the bytes choose the tile size
 * (96-256 px, square or not), 2-9 tiles, overlap, grid jitter, offset errors, K of either sign up to
 * |K| r^2 = 0.3 at the far corner, a centre up to half a tile outside it, noise, exposure, bit depth,
 * blank / saturated / periodic regions (in the specimen or in one tile's image), duplicated images, and
 * the texture (procedural, or the real EM images of ../shared where present).
 * Whatever comes, estimate must either succeed (exit 0 with a result.json) or refuse cleanly (exit 1, one
 * line on stderr, no result.json or corrected.xml); an internal error (an uncaught exception) fails with
 * the --debug stack trace.
 * <p>
 * The normal run replays the seed corpus in src/test/resources/.../EstimateFuzzTestInputs; fuzz for real
 * with {@code JAZZER_FUZZ=1 mvn -B test -Dtest=EstimateFuzzTest}. With
 * {@code -Doverlaplens.fuzz.findings=DIR} a crash does not stop the fuzzer: its input and stack trace are
 * appended to DIR (one file per distinct trace), so one run surveys many crashes.
 */
class EstimateFuzzTest {

	/** Small procedural images (fast, no dependence on ../shared), and the real EM images where present. */
	private static final EmTextures PROCEDURAL = EmTextures.procedural(192, 5, 3);
	private static EmTextures real;

	/** The real ssTEM texture gives many more matches, so more runs reach the fit; without ../shared, procedural. */
	private static synchronized EmTextures real() {
		if (real == null) real = EmTextures.realAvailable() ? EmTextures.real() : PROCEDURAL;
		return real;
	}

	/** Longer than the parsers' 60 s: one execution renders a montage and runs the whole pipeline. */
	@FuzzTest(maxDuration = "180s")
	void estimate(final byte[] data) throws IOException {
		final Path dir = Files.createTempDirectory("estimate-fuzz");
		try {
			final MontageRenderer.Options o = options(new FuzzChoices(data));
			final RenderedMontage m = MontageRenderer.render(o, dir.resolve("montage"));
			final Path out = dir.resolve("out");
			final Accuracy.Run r = Accuracy.estimate(m.project, out, 1);
			final String err = r.err.trim();
			if (r.rc == 1 && err.contains("internal error")) {
				final Accuracy.Run debug = Accuracy.estimate(m.project, dir.resolve("out-debug"), 1, "--debug");
				report(data, err, debug.err);
				return;
			}
			assertFalse(err.contains("\tat ") || err.contains("Exception in thread"), "no stack trace: " + err);
			if (r.rc == 0) {
				assertTrue(Files.isRegularFile(out.resolve("result.json")), "exit 0 without result.json: " + r.out);
				return;
			}
			assertEquals(1, r.rc, "exit status; stderr: " + err);
			assertEquals(1, err.split("\n").length, "one line on stderr: " + err);
			assertTrue(err.startsWith("overlap-lens estimate: "), err);
			assertFalse(Files.exists(out.resolve("result.json")), "result.json after a refusal: " + err);
			assertFalse(Files.exists(out.resolve("corrected.xml")), "corrected.xml after a refusal: " + err);
		}
		finally {
			delete(dir);
		}
	}

	static MontageRenderer.Options options(final FuzzChoices c) {
		final MontageRenderer.Options o = new MontageRenderer.Options();
		o.tileWidth = c.pick(96, 256);
		o.tileHeight = c.flag() ? o.tileWidth : c.pick(96, 256);
		o.columns = c.pick(1, 3);
		o.rows = c.pick(1, 3);
		if (o.columns * o.rows < 2) o.columns = 2;
		o.overlap = c.pick(5, 50) / 100.0;
		o.jitter = c.pick(0, 20);
		o.offsetError = c.pick(0, 60);
		// centre from half a tile outside to half a tile beyond; K up to |K| r^2 = 0.3 at the farthest corner
		o.centerX = (c.pick(0, 200) - 50) / 100.0 * o.tileWidth;
		o.centerY = (c.pick(0, 200) - 50) / 100.0 * o.tileHeight;
		final double far2 = Math.pow(Math.max(o.centerX, o.tileWidth - 1 - o.centerX), 2) + Math.pow(Math.max(o.centerY,
			o.tileHeight - 1 - o.centerY), 2);
		o.k = (c.pick(0, 200) - 100) / 100.0 * 0.3 / far2;
		o.noise = c.pick(0, 30) / 100.0;
		o.exposure = c.pick(0, 20) / 100.0;
		o.bitDepth = c.flag() ? 16 : 8;
		o.seed = c.pick(0, 65535);
		final int tiles = o.columns * o.rows;
		for (int n = c.pick(0, 3); n > 0; n--) {
			final MosaicSpecimen.DefectKind kind = c.oneOf(MosaicSpecimen.DefectKind.values());
			final int tile = c.pick(-1, tiles - 1); // -1: in the specimen, seen by every tile
			final double scaleX = tile < 0 ? o.columns * o.tileWidth : o.tileWidth;
			final double scaleY = tile < 0 ? o.rows * o.tileHeight : o.tileHeight;
			final MosaicSpecimen.Defect d = new MosaicSpecimen.Defect(kind, c.pick(-20, 100) / 100.0 * scaleX, c.pick(-20,
				100) / 100.0 * scaleY, c.pick(0, 120) / 100.0 * scaleX, c.pick(0, 120) / 100.0 * scaleY, c.pick(3, 40));
			if (tile < 0) o.worldDefects.add(d);
			else o.tileDefects.computeIfAbsent(tile, t -> new ArrayList<>()).add(d);
		}
		if (c.flag()) {
			o.duplicateOf = new int[tiles];
			java.util.Arrays.fill(o.duplicateOf, -1);
			final int j = c.pick(1, tiles - 1);
			o.duplicateOf[j] = c.pick(0, j - 1);
			o.duplicateSameFile = c.flag();
		}
		o.textures = c.flag() ? real() : PROCEDURAL;
		return o;
	}

	/** Fails, or with -Doverlaplens.fuzz.findings=DIR records the crash and lets the fuzzer go on. */
	private static void report(final byte[] data, final String line, final String trace) throws IOException {
		final String findings = System.getProperty("overlaplens.fuzz.findings");
		if (findings == null) throw new AssertionError(line + "\n" + trace + "\ninput: " + hex(data));
		// one file per distinct top of the trace (the exception and its first 3 frames of our code)
		final StringBuilder key = new StringBuilder();
		int frames = 0;
		for (final String l : trace.split("\n")) {
			if (key.length() == 0 && !l.startsWith("\t")) key.append(l.replaceAll(":.*", ""));
			if (l.startsWith("\tat org.overlaplens.") && frames++ < 3) key.append(l.trim());
		}
		final Path dir = Paths.get(findings);
		Files.createDirectories(dir);
		final Path file = dir.resolve("crash-" + sha1(key.toString()).substring(0, 12) + ".txt");
		final boolean first = !Files.exists(file);
		Files.write(file, ((first ? line + "\n" + trace + "\n" : "") + "input: " + hex(data) + "\n").getBytes(
			StandardCharsets.UTF_8), StandardOpenOption.CREATE, StandardOpenOption.APPEND);
	}

	static String hex(final byte[] data) {
		final StringBuilder b = new StringBuilder();
		for (final byte x : data) b.append(String.format("%02x", x & 0xFF));
		return b.toString();
	}

	private static String sha1(final String s) {
		try {
			final byte[] d = MessageDigest.getInstance("SHA-1").digest(s.getBytes(StandardCharsets.UTF_8));
			return hex(d);
		}
		catch (final NoSuchAlgorithmException e) {
			throw new IllegalStateException(e);
		}
	}

	private static void delete(final Path dir) throws IOException {
		try (Stream<Path> s = Files.walk(dir)) {
			for (final Path p : (Iterable<Path>) s.sorted(Comparator.reverseOrder())::iterator) Files.deleteIfExists(p);
		}
	}

}
