package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.LinkedHashMap;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.pipeline.ApplyOptionSpecs;
import org.overlaplens.pipeline.DemoOptionSpecs;
import org.overlaplens.pipeline.EstimateOptionSpecs;
import org.overlaplens.pipeline.FeaturesOptionSpecs;
import org.overlaplens.pipeline.FitPipelineOptionSpecs;
import org.overlaplens.pipeline.PlanOptionSpecs;
import org.overlaplens.pipeline.SynthOptionSpecs;
import org.overlaplens.pipeline.UndistortOptionSpecs;
import org.overlaplens.util.OptionSet;

/**
 * docs/cli.md's option tables are the options model's: each sits between {@code <!-- options: NAME -->} and
 * {@code <!-- end options -->} and must be what {@link OptionTable} makes of the command's set. Run with
 * {@code -Doverlaplens.writeDocs=true} to rewrite them after changing an option.
 */
class OptionTableTest {

	static Map<String, OptionSet<?>> sets() {
		final Map<String, OptionSet<?>> m = new LinkedHashMap<>();
		m.put("estimate", EstimateOptionSpecs.SET);
		m.put("fit", FitPipelineOptionSpecs.SET);
		m.put("plan", PlanOptionSpecs.SET);
		m.put("apply", ApplyOptionSpecs.SET);
		m.put("undistort", UndistortOptionSpecs.SET);
		m.put("features", FeaturesOptionSpecs.SET);
		m.put("synth", SynthOptionSpecs.SET);
		m.put("demo", DemoOptionSpecs.SET);
		return m;
	}

	@Test
	void docsTablesAreTheOptionsModels() throws Exception {
		final Path doc = Paths.get("docs", "cli.md");
		final String text = new String(Files.readAllBytes(doc), StandardCharsets.UTF_8);
		String updated = text;
		for (final Map.Entry<String, OptionSet<?>> e : sets().entrySet()) {
			final String start = "<!-- options: " + e.getKey() + " -->\n", end = "<!-- end options -->";
			final int i = updated.indexOf(start);
			assertTrue(i >= 0, "docs/cli.md has the table of " + e.getKey() + " (" + start.trim() + ")");
			final int j = updated.indexOf(end, i);
			assertTrue(j > i, "the table of " + e.getKey() + " ends with " + end);
			updated = updated.substring(0, i + start.length()) + OptionTable.markdown(e.getValue()) + updated.substring(j);
		}
		if (Boolean.getBoolean("overlaplens.writeDocs") && !updated.equals(text)) Files.write(doc, updated.getBytes(
			StandardCharsets.UTF_8));
		else assertEquals(updated, text, "docs/cli.md's option tables differ from the options model: rerun this test " +
			"with -Doverlaplens.writeDocs=true");
	}

	/** The table names each option, its default and bounds, the Fiji parameter and the result.json key. */
	@Test
	void aRowSaysWhatTheModelDeclares() {
		final String t = OptionTable.markdown(EstimateOptionSpecs.SET);
		assertTrue(t.contains("| `--folds K` | 5 | 2..100 | Folds of the held-out validation. | `folds` | `folds` |"), t);
		assertTrue(t.contains("| `--norm T` | 200 | > 0, <= 10000 |"), t);
		assertTrue(t.contains("| `PROJECT.xml` | (required) |"), t);
		assertTrue(t.contains("| **Matching** |"), t);
		assertTrue(OptionTable.markdown(SynthOptionSpecs.SET).contains("| `--bit-depth 8\\|16` |"), "a | inside a " +
			"cell is escaped");
	}
}
