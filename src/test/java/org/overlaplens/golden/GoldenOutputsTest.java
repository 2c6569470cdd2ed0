package org.overlaplens.golden;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.cli.Main;

/**
 * Refactoring guard: result.json, corrected.xml and matches.csv of two small synthetic montages, each estimated
 * through the command line with the options that take different paths through the fit (the default reprojection
 * LM with an offset sweep; the method's mean-distance objective with a regulariser; auto model choice with
 * k-fold), must stay byte-identical to the files under src/test/resources/org/overlaplens/golden/. The run's
 * temporary folder is written as {@code $DIR} so the files do not depend on where the test runs.
 *
 * A deliberate change of output (a new field) regenerates them:
 * {@code mvn test -Dtest=GoldenOutputsTest -Dgolden.update=true}, then review the diff before committing.
 */
class GoldenOutputsTest {

	static final Path GOLDEN = Paths.get("src/test/resources/org/overlaplens/golden");
	static final String[] FILES = { "result.json", "corrected.xml", "matches.csv" };

	@TempDir
	Path dir;

	@Test
	void twoByTwoDefaultWithSweep() throws IOException {
		final Path project = synth("m", "--tile", "768", "--layout", "2x2", "--offset-error", "3", "--seed", "3");
		estimate("2x2-default", project, "--sweep-dx", "-4:4:4", "--sweep-dy", "-4:4:4");
	}

	@Test
	void twoByTwoMeanDistanceObjectiveWithRegulariser() throws IOException {
		final Path project = synth("m", "--tile", "768", "--layout", "2x2", "--offset-error", "3", "--seed", "3");
		estimate("2x2-paper-r2", project, "--model", "division", "--tile-model", "translation", "--objective", "paper", "--regularizer", "r2", "--lambda", "0.5");
	}

	@Test
	void threeByThreeSixteenBitAutoModel() throws IOException {
		final Path project = synth("m", "--tile", "512", "--layout", "3x3", "--bit-depth", "16", "--offset-error", "2",
			"--seed", "5");
		estimate("3x3-auto", project, "--model", "auto", "--tile-model", "rigid", "--folds", "3", "--seed", "7");
	}

	private Path synth(final String name, final String... args) {
		final Path out = dir.resolve(name);
		final List<String> a = new ArrayList<>(Arrays.asList("synth", "--out", out.toString(), "--threads", "2"));
		a.addAll(Arrays.asList(args));
		run(a);
		return out.resolve("project.xml");
	}

	private void estimate(final String name, final Path project, final String... args) throws IOException {
		final Path out = dir.resolve(name);
		final List<String> a = new ArrayList<>(Arrays.asList("estimate", project.toString(), "--out", out.toString(),
			"--threads", "2"));
		a.addAll(Arrays.asList(args));
		run(a);
		final boolean update = Boolean.getBoolean("golden.update");
		for (final String f : FILES) {
			final String got = software(new String(Files.readAllBytes(out.resolve(f)), StandardCharsets.UTF_8).replace(dir
				.toAbsolutePath().toString(), "$DIR").replace(dir.toString(), "$DIR"));
			final Path golden = GOLDEN.resolve(name).resolve(f);
			if (update) {
				Files.createDirectories(golden.getParent());
				Files.write(golden, got.getBytes(StandardCharsets.UTF_8));
				continue;
			}
			final String want = new String(Files.readAllBytes(golden), StandardCharsets.UTF_8);
			assertEquals(want, got, name + "/" + f + " differs from " + golden + " (a deliberate change: rerun with " +
				"-Dgolden.update=true and review the diff)");
		}
	}

	/** result.json's "software" changes with every commit: its version and commit read $VERSION, $COMMIT. */
	static String software(final String text) {
		final Matcher m = Pattern.compile("\"software\": \\{[^}]*\\}").matcher(text);
		if (!m.find()) return text;
		final String block = m.group().replaceAll("(\"version\": )\"[^\"]*\"", "$1\"\\$VERSION\"").replaceAll(
			"(\"commit\": )\"[^\"]*\"", "$1\"\\$COMMIT\"");
		return text.substring(0, m.start()) + block + text.substring(m.end());
	}

	private static void run(final List<String> args) {
		final StringWriter out = new StringWriter(), err = new StringWriter();
		final int rc = Main.run(args.toArray(new String[0]), new PrintWriter(out), new PrintWriter(err));
		assertEquals(0, rc, String.join(" ", args) + "\n" + out + err);
	}
}
