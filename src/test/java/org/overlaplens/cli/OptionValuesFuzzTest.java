package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;

/**
 * Every option of every command, given values a user might mistype (empty, NaN, infinite, negative, huge,
 * words for numbers, numbers for words, seeded random bytes): the command line answers with one line and exit 1
 * or 2, never an internal error or a stack trace. The input is a file that does not exist, so a value that passes
 * ends at "cannot read" (or another one-line refusal) before any work.
 */
class OptionValuesFuzzTest {

	private static final String[] VALUES = { "", " ", "NaN", "-NaN", "Infinity", "-Infinity", "1e309", "-1", "0",
		"-0", "2147483648", "9223372036854775808", "1e-320", "abc", "a,b", "1,2,3", "0:0:0", "1:0:1", "::", "oid:",
		"oid:x", "#", "x.json#-1", "%s%n", "\u00e9\u6f22", "--", "-5:5:0" };

	@Test
	void everyOptionOfEveryCommandRefusesBadValuesInOneLine(@TempDir final Path dir) {
		final String missing = dir.resolve("no-such-input.xml").toString(), out = dir.resolve("out").toString();
		final SplittableRandom random = new SplittableRandom(27);
		int runs = 0;
		final List<String> before = entries(Paths.get(""));
		for (final Map.Entry<String, OptionSet<?>> e : OptionTableTest.sets().entrySet()) {
			// plan and demo take no input that could be missing: a valid value runs them whole (minutes each)
			if (e.getKey().equals("plan") || e.getKey().equals("demo")) continue;
			for (final OptionSpec<?> s : e.getValue().specs()) {
				if (s.position() >= 0 || s.kind() == OptionSpec.Kind.FLAG) continue;
				final List<String> values = new ArrayList<>(Arrays.asList(VALUES));
				values.add(randomText(random));
				for (final String v : values) {
					final List<String> args = new ArrayList<>();
					args.add(e.getKey());
					if (e.getKey().equals("synth")) {
						// a layout of no tiles (or a tile too small) is refused before anything is rendered or written
						args.add(s.name().equals("--layout") ? "--tile=10" : "--layout=0x1");
					}
					else args.add(missing);
					// the other required options, valid, so the one under test is what is judged
					for (final OptionSpec<?> r : e.getValue().specs())
						if (r.isRequired() && r.position() < 0 && r != s) args.addAll(Arrays.asList(r.name(), valid(r, dir)));
					if (!s.name().equals("--out") && e.getValue().find("--out") != null && !e.getValue().find("--out")
						.isRequired()) args.addAll(Arrays.asList("--out", out));
					args.add(s.name() + "=" + v);
					final StringWriter o = new StringWriter(), err = new StringWriter();
					final int rc = Main.run(args.toArray(new String[0]), new PrintWriter(o), new PrintWriter(err));
					final String what = String.join(" ", args) + " -> " + rc + ": " + err;
					runs++;
					if (rc == 0) continue; // a value that is valid and a run that needs no input (plan, demo)
					assertTrue(rc == 1 || rc == 2, what);
					assertEquals(1, err.toString().trim().split("\n").length, "one line: " + what);
					assertFalse(err.toString().contains("internal error") || err.toString().contains("Exception"), what);
				}
			}
		}
		assertTrue(runs > 500, runs + " runs");
		assertEquals(before, entries(Paths.get("")), "no run wrote into the working folder");
	}

	private static List<String> entries(final Path folder) {
		final List<String> names = new ArrayList<>();
		try (java.util.stream.Stream<Path> s = java.nio.file.Files.list(folder.toAbsolutePath())) {
			s.forEach(p -> names.add(p.getFileName().toString()));
		}
		catch (final java.io.IOException e) {
			throw new java.io.UncheckedIOException(e);
		}
		java.util.Collections.sort(names);
		return names;
	}

	private static String valid(final OptionSpec<?> r, final Path dir) {
		switch (r.name()) {
			case "--tile-size": return "100,100";
			case "--model": return dir.resolve("no-such-result.json").toString();
			default: return dir.resolve("x").toString();
		}
	}

	private static String randomText(final SplittableRandom r) {
		final StringBuilder s = new StringBuilder();
		for (int i = 0; i < 12; i++) s.append((char) (33 + r.nextInt(94)));
		return s.toString();
	}
}
