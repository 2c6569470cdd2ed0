package org.overlaplens;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;

/**
 * The house of DEVELOPERS.md: which package may use which. Every reference from one of our packages to another
 * (an import, a static import, or a fully qualified name in code) must be listed here; the list has no cycle, so
 * no import runs up. A new package must be added here (and to DEVELOPERS.md) before it can be used.
 */
class LayeringTest {

	static final Path MAIN = Paths.get("src/main/java/org/overlaplens");

	/** Package -> the packages of ours it may use (OverlapLensException, in the root package, is open to all). */
	static final Map<String, Set<String>> ALLOWED = new LinkedHashMap<>();
	static {
		// ground floor
		allow("util");
		// pure algorithms on plain arrays
		allow("model", "util");
		allow("sift", "util");
		allow("render", "util");
		allow("resample", "util");
		allow("match", "sift", "util");
		allow("synth", "model", "util");
		allow("trakem2", "model", "util");
		allow("fit", "match", "model", "util");
		allow("analysis", "match", "sift", "util");
		// adapters: file formats of the algorithms' data, ImageJ and TIFF images, figures
		allow("io", "analysis", "fit", "match", "model", "render", "sift", "synth", "trakem2", "util");
		allow("image", "sift", "synth", "util");
		allow("plot", "analysis", "fit", "match", "model", "util");
		allow("report", "analysis", "fit", "match", "model", "plot", "trakem2", "util");
		// the one place that runs the steps
		allow("pipeline", "analysis", "fit", "image", "io", "match", "model", "plot", "render", "report", "resample",
			"sift", "synth", "trakem2", "util");
		// front ends: parse options (whose types live in the algorithm packages) and call pipeline
		allow("cli", "pipeline", "fit", "model", "resample", "sift", "util");
		allow("fiji", "pipeline", "fit", "model", "sift", "util");
	}

	private static void allow(final String pkg, final String... uses) {
		ALLOWED.put(pkg, new HashSet<>(Arrays.asList(uses)));
	}

	static final Pattern REFERENCE = Pattern.compile("\\borg\\.overlaplens\\.([a-z][a-z0-9]*)\\.");

	@Test
	void everyPackageUsesOnlyThePackagesBelowIt() throws IOException {
		final List<String> violations = new ArrayList<>();
		final Set<String> unknown = new TreeSet<>();
		try (Stream<Path> files = Files.walk(MAIN)) {
			for (final Path f : files.filter(p -> p.toString().endsWith(".java")).collect(Collectors.toList())) {
				final Path rel = MAIN.relativize(f);
				if (rel.getNameCount() < 2) continue; // the root package: OverlapLensException
				final String pkg = rel.getName(0).toString();
				final Set<String> allowed = ALLOWED.get(pkg);
				if (allowed == null) {
					unknown.add(pkg);
					continue;
				}
				final Matcher m = REFERENCE.matcher(code(f));
				while (m.find()) {
					final String used = m.group(1);
					if (!used.equals(pkg) && !allowed.contains(used)) violations.add(rel + " uses " + used);
				}
			}
		}
		assertTrue(unknown.isEmpty(), "packages missing from LayeringTest.ALLOWED and DEVELOPERS.md: " + unknown);
		assertEquals(new ArrayList<String>(), violations.stream().distinct().collect(Collectors.toList()),
			"references that run against the layering");
	}

	@Test
	void theLayeringHasNoCycle() {
		final Set<String> done = new HashSet<>();
		for (final String p : ALLOWED.keySet()) visit(p, new ArrayList<>(), done);
	}

	private static void visit(final String p, final List<String> path, final Set<String> done) {
		assertTrue(!path.contains(p), "cycle: " + path + " -> " + p);
		if (!done.add(p)) return;
		path.add(p);
		for (final String q : ALLOWED.getOrDefault(p, new HashSet<>())) visit(q, path, done);
		path.remove(path.size() - 1);
	}

	@Test
	void theCheckSeesAnUpwardImport() {
		final Matcher m = REFERENCE.matcher("import org.overlaplens.pipeline.Progress;");
		assertTrue(m.find());
		assertEquals("pipeline", m.group(1));
		assertTrue(!ALLOWED.get("sift").contains(m.group(1)));
	}

	/** The source without comments, so a javadoc mention is not a dependency. */
	static String code(final Path f) throws IOException {
		final String s = new String(Files.readAllBytes(f), StandardCharsets.UTF_8);
		return s.replaceAll("(?s)/\\*.*?\\*/", " ").replaceAll("(?m)^\\s*//.*$", " ");
	}
}
