package org.overlaplens;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.overlaplens.pipeline.MontageInput;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;

/**
 * The README and docs/*.md as a reader follows them: every relative link names a file of the repository and every
 * #anchor a heading of its page (GitHub's anchors), the README keeps the two commands of a fresh machine, and the
 * example render tile spec file of docs/render.md reads as the tiles it describes.
 */
class DocsTest {

	private static final Pattern LINK = Pattern.compile("\\]\\(([^)\\s]+)\\)");
	private static final Pattern HEADING = Pattern.compile("^#{1,6}\\s+(.+?)\\s*#*\\s*$");

	static List<Path> pages() throws IOException {
		final List<Path> pages = new ArrayList<>();
		pages.add(Paths.get("README.md"));
		try (Stream<Path> s = Files.list(Paths.get("docs"))) {
			pages.addAll(s.filter(p -> p.toString().endsWith(".md")).sorted().collect(Collectors.toList()));
		}
		return pages;
	}

	/** The page's lines, with fenced code blocks and inline code blanked. */
	static List<String> prose(final Path page) throws IOException {
		final List<String> out = new ArrayList<>();
		boolean fenced = false;
		for (final String line : Files.readAllLines(page, StandardCharsets.UTF_8)) {
			if (line.trim().startsWith("```")) fenced = !fenced;
			out.add(fenced || line.trim().startsWith("```") ? "" : line.replaceAll("`[^`]*`", "``"));
		}
		return out;
	}

	/** GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens; repeats get -1, -2. */
	static String slug(final String heading) {
		final String text = heading.replaceAll("\\[([^\\]]*)\\]\\([^)]*\\)", "$1").replace("`", "");
		final StringBuilder b = new StringBuilder();
		for (final char c : text.toLowerCase(Locale.ROOT).toCharArray())
			if (Character.isLetterOrDigit(c) || c == '-' || c == '_') b.append(c);
			else if (c == ' ') b.append('-');
		return b.toString();
	}

	static Set<String> anchors(final Path page) throws IOException {
		final Set<String> anchors = new LinkedHashSet<>();
		final Map<String, Integer> seen = new HashMap<>();
		boolean fenced = false;
		for (final String line : Files.readAllLines(page, StandardCharsets.UTF_8)) {
			if (line.trim().startsWith("```")) fenced = !fenced;
			if (fenced) continue;
			final Matcher m = HEADING.matcher(line);
			if (!m.matches()) continue;
			final String s = slug(m.group(1));
			final int n = seen.merge(s, 1, Integer::sum);
			anchors.add(n == 1 ? s : s + "-" + (n - 1));
		}
		return anchors;
	}

	@Test
	void slugsAreGitHubs() {
		assertEquals("model-choice---model-auto", slug("Model choice (`--model auto`)"));
		assertEquals("the-reports-scale-end-to-end", slug("The report's scale, end to end"));
		assertEquals("lenscorrectionnonlineartransform", slug("lenscorrection.NonLinearTransform"));
		assertEquals("spark-all-layers-one-machine-local2-and-a-standalone-cluster", slug(
			"Spark all layers: one machine, local[2] and a standalone cluster"));
	}

	@Test
	void everyRelativeLinkAndAnchorResolves() throws IOException {
		final List<String> broken = new ArrayList<>();
		int links = 0;
		for (final Path page : pages()) {
			int lineNo = 0;
			for (final String line : prose(page)) {
				lineNo++;
				final Matcher m = LINK.matcher(line);
				while (m.find()) {
					final String target = m.group(1);
					if (target.matches("^[a-zA-Z][a-zA-Z0-9+.-]*:.*")) continue; // https:, mailto:
					links++;
					final int hash = target.indexOf('#');
					final String file = hash < 0 ? target : target.substring(0, hash);
					final Path to = file.isEmpty() ? page : page.toAbsolutePath().getParent().resolve(file).normalize();
					final String where = page + " line " + lineNo + ": " + target;
					if (!Files.exists(to)) broken.add(where + " (no such file)");
					else if (hash >= 0 && !(to.toString().endsWith(".md") && anchors(to).contains(target.substring(hash + 1))))
						broken.add(where + " (no such heading)");
				}
			}
		}
		assertTrue(links > 40, "the pages link each other: " + links);
		assertTrue(broken.isEmpty(), String.join("\n", broken));
	}

	@Test
	void theReadmeIsShortAndKeepsTheTwoCommands() throws IOException {
		final List<String> readme = Files.readAllLines(Paths.get("README.md"), StandardCharsets.UTF_8);
		assertTrue(readme.size() <= 250, "README.md has " + readme.size() + " lines");
		final String text = String.join("\n", readme);
		assertTrue(text.contains("```\nmvn -B -q package -DskipTests && java -jar target/overlap-lens.jar demo --out demo-out\n```"),
			"the main job in a code block");
		assertTrue(text.contains("```\nmvn -B verify\n```"), "the tests in a code block");
		// one spelling of the jar: from a checkout, target/overlap-lens.jar
		for (final Path page : pages())
			for (final String line : Files.readAllLines(page, StandardCharsets.UTF_8))
				assertFalse(line.matches(".*java -jar overlap-lens\\.jar.*"), page + ": " + line);
	}

	/** docs/examples/render-tile-specs.json, read by estimate's own reader: four tiles, placed as they say. */
	@Test
	void theExampleRenderTileSpecsReadAsTheTilesTheyDescribe() {
		final Path specs = Paths.get("docs", "examples", "render-tile-specs.json");
		final TrakEM2Project p = MontageInput.read(specs).project;
		assertEquals(1, p.layers().size());
		final List<TrakEM2Patch> tiles = p.layers().get(0).patches();
		assertEquals(4, tiles.size());
		final String[] names = { "tile_r0_c0", "tile_r0_c1", "tile_r1_c0", "tile_r1_c1" };
		final double[][] at = { { 0, 0 }, { 1846.967, -1.683 }, { 15.067, 1835.367 }, { 1837.933, 1836.633 } };
		for (int i = 0; i < 4; i++) {
			final TrakEM2Patch t = tiles.get(i);
			assertEquals(names[i], t.title);
			assertEquals(2048, t.oWidth);
			assertEquals(2048, t.oHeight);
			assertEquals(255, t.max, 0);
			assertFalse(t.hasCoordinateTransform(), "no lens correction yet");
			assertArrayEquals(new double[] { 1, 0, 0, 1, at[i][0], at[i][1] }, t.affine(), 1e-12, names[i]);
			assertEquals(specs.toAbsolutePath().getParent().resolve(names[i] + ".tif"), t.imagePath);
		}
	}
}
