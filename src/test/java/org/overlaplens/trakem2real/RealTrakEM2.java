package org.overlaplens.trakem2real;

import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assertions.fail;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.overlaplens.util.Json;

/**
 * Real TrakEM2 for tests, in a child JVM: the jars of ../shared/trakem2/jars (TrakEM2, mpicbg and the libraries
 * that are not on Maven Central, compiled from their public sources) plus the Maven Central artifacts its README
 * lists, which the pom declares as test-scoped dependencies and which are picked out of this JVM's test class
 * path. The plugin's own compile class path never sees the shared jars. A driver is a Groovy script of
 * src/test/resources/org/overlaplens/trakem2real/ run by Groovy's own main; it writes one JSON object the test
 * asserts on. Tests skip with a message when ../shared/trakem2 is absent (a user's clone has none).
 */
public final class RealTrakEM2 {

	private RealTrakEM2() {}

	/** Where the shared jars are, relative to the module root (surefire's working directory). */
	public static final Path JARS = Paths.get("..", "shared", "trakem2", "jars");

	/** The file-name stems of the Maven Central part of the class path (../shared/trakem2/README.md). */
	static final List<String> CENTRAL = Arrays.asList("ij-1.54p", "jama-1.0.3", "imglib2-7.1.4", "commons-codec-1.15",
		"ejml-core-0.43.1", "ejml-ddense-0.43.1", "slf4j-api-1.7.36", "jfreechart-1.5.3", "vecmath-1.7.2",
		"java3d-core-1.7.2", "groovy-4.0.24", "groovy-json-4.0.24",
		// what the plugin's own classes need inside Fiji (the estimate script calls the pipeline)
		"commons-math3-", "gson-");

	/** What Java 17 needs for TrakEM2 (openFSProject touches JTree internals; mipmap writing java.io). */
	public static final List<String> ADD_OPENS = Arrays.asList("java.desktop/javax.swing", "java.base/java.io",
		"java.base/java.lang", "java.base/java.util", "java.desktop/java.awt");

	/** A driver that takes longer hangs (e.g. on a modal dialog under Xvfb). */
	static final int TIMEOUT_S = 150;

	/** Skips the calling test, with a message, where ../shared/trakem2 is absent. */
	public static void assumeAvailable() {
		skipUnless(Files.isRegularFile(JARS.resolve("TrakEM2.jar")), "no real TrakEM2 at " + JARS.toAbsolutePath()
			.normalize() + " (../shared/trakem2 is there only in the developers' checkout and CI)");
	}

	/** An assumption in {@code @BeforeAll} skips the class without a line in Maven's output: say it on stderr too. */
	private static void skipUnless(final boolean condition, final String why) {
		if (!condition) System.err.println("[real TrakEM2] skipped: " + why);
		assumeTrue(condition, "skipped: " + why);
	}

	/** Skips where there is no X virtual frame buffer (Debian package xvfb) for a real TrakEM2 Display. */
	public static void assumeXvfb() {
		skipUnless(onPath("xvfb-run"), "no xvfb-run (Debian package xvfb) for a real TrakEM2 Display");
	}

	private static boolean onPath(final String program) {
		final String path = System.getenv("PATH");
		if (path == null) return false;
		for (final String dir : path.split(File.pathSeparator))
			if (new File(dir, program).canExecute()) return true;
		return false;
	}

	/** The child JVM's class path: the shared jars, the Central artifacts, our classes and test classes. */
	public static List<String> classpath() {
		final List<String> cp = new ArrayList<>();
		try (Stream<Path> jars = Files.list(JARS)) {
			jars.filter(p -> p.toString().endsWith(".jar")).sorted().forEach(p -> cp.add(p.toAbsolutePath().normalize()
				.toString()));
		}
		catch (final IOException e) {
			throw new IllegalStateException(JARS + ": " + e.getMessage());
		}
		String test = System.getProperty("surefire.test.class.path");
		if (test == null || test.isEmpty()) test = System.getProperty("java.class.path");
		final List<String> ours = Arrays.asList(test.split(File.pathSeparator));
		for (final String stem : CENTRAL) {
			final List<String> hits = ours.stream().filter(e -> new File(e).getName().startsWith(stem) && e.endsWith(
				".jar") && !new File(e).getName().contains("-sources")).collect(Collectors.toList());
			if (hits.isEmpty()) fail("the test class path lacks " + stem + "*.jar (a test-scoped dependency in pom.xml)");
			cp.add(hits.get(0));
		}
		cp.add(Paths.get("target", "classes").toAbsolutePath().toString());
		cp.add(Paths.get("target", "test-classes").toAbsolutePath().toString());
		return cp;
	}

	/**
	 * Prints the arguments a JVM needs for real TrakEM2 ({@code --add-opens} flags, then {@code -cp} and the class
	 * path), one per line, for benchmark scripts; run from the module root with the test class path, e.g.
	 * {@code java -cp target/test-classes:$(test class path) org.overlaplens.trakem2real.RealTrakEM2}.
	 */
	public static void main(final String[] args) {
		if (!Files.isRegularFile(JARS.resolve("TrakEM2.jar"))) {
			System.err.println("RealTrakEM2: no " + JARS.resolve("TrakEM2.jar").toAbsolutePath().normalize());
			System.exit(1);
		}
		for (final String o : ADD_OPENS) System.out.println("--add-opens=" + o + "=ALL-UNNAMED");
		System.out.println("-cp");
		System.out.println(String.join(File.pathSeparator, classpath()));
	}

	/** What a driver left: its exit status, its output (stdout and stderr), and its JSON answer. */
	public static final class Run {
		public final int status;
		public final String log;
		public final Map<String, Object> answer;

		Run(final int status, final String log, final Map<String, Object> answer) {
			this.status = status;
			this.log = log;
			this.answer = answer;
		}
	}

	/**
	 * Runs driver {@code name} (a resource of this package) in a child JVM in {@code dir}, under xvfb-run when
	 * {@code display}, with {@code args}; its last argument is the JSON file it must write. Fails the test when
	 * the driver fails or writes no answer.
	 */
	@SuppressWarnings("unchecked")
	public static Run run(final String name, final Path dir, final boolean display, final String... args)
		throws Exception
	{
		assumeAvailable();
		if (display) assumeXvfb();
		final Path driver = Paths.get("src", "test", "resources", "org", "overlaplens", "trakem2real", name)
			.toAbsolutePath();
		assertTrue(Files.isRegularFile(driver), driver + " exists");
		final Path answer = dir.resolve(name.replace(".groovy", "") + "-answer.json");
		Files.deleteIfExists(answer);
		final List<String> cmd = new ArrayList<>();
		if (display) cmd.addAll(Arrays.asList("xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"));
		cmd.add(Paths.get(System.getProperty("java.home"), "bin", "java").toString());
		cmd.add("-Xmx1g");
		for (final String o : ADD_OPENS) cmd.add("--add-opens=" + o + "=ALL-UNNAMED");
		cmd.add("-Djava.awt.headless=" + !display);
		// Fiji's folder, where the estimate script finds the apply script beside it
		cmd.add("-Dij.dir=" + dir.resolve("Fiji.app").toAbsolutePath());
		cmd.add("-Duser.home=" + dir.toAbsolutePath());
		cmd.add("-Djava.util.prefs.userRoot=" + dir.resolve("prefs").toAbsolutePath());
		cmd.add("-cp");
		cmd.add(String.join(File.pathSeparator, classpath()));
		cmd.add("groovy.ui.GroovyMain");
		cmd.add(driver.toString());
		cmd.addAll(Arrays.asList(args));
		cmd.add(answer.toAbsolutePath().toString());
		final Path log = dir.resolve(name.replace(".groovy", "") + "-log.txt");
		final Process p = new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true).redirectOutput(log
			.toFile()).start();
		if (!p.waitFor(TIMEOUT_S, TimeUnit.SECONDS)) {
			// xvfb-run's java is a grandchild: end it too
			p.descendants().forEach(ProcessHandle::destroyForcibly);
			p.destroyForcibly();
			fail(name + " took over " + TIMEOUT_S + " s; its log: " + tail(log));
		}
		final String text = new String(Files.readAllBytes(log), StandardCharsets.UTF_8);
		if (p.exitValue() != 0 || !Files.isRegularFile(answer)) fail(name + " failed (exit " + p.exitValue() +
			"); its log:\n" + tail(log));
		return new Run(p.exitValue(), text, (Map<String, Object>) Json.parse(new String(Files.readAllBytes(answer),
			StandardCharsets.UTF_8)));
	}

	private static String tail(final Path log) throws IOException {
		if (!Files.exists(log)) return "(none)";
		final String t = new String(Files.readAllBytes(log), StandardCharsets.UTF_8);
		return t.length() > 6000 ? "..." + t.substring(t.length() - 6000) : t;
	}

	private static final Pattern FILE = Pattern.compile("<file>\\s*<source>([^<]+)</source>\\s*<outputDirectory>([^<]+)" +
		"</outputDirectory>\\s*<destName>([^<]+)</destName>\\s*</file>");

	/**
	 * Lays out {@code dir}/Fiji.app/scripts as src/assembly/fiji.xml packages the scripts into target/fiji (a test
	 * runs before the package phase, so it copies them as that descriptor says) and returns the installed path of
	 * each source, e.g. scripts/apply_result_in_trakem2.groovy.
	 */
	public static Map<String, Path> installScripts(final Path dir) throws IOException {
		final String assembly = new String(Files.readAllBytes(Paths.get("src", "assembly", "fiji.xml")),
			StandardCharsets.UTF_8);
		final Map<String, Path> installed = new java.util.LinkedHashMap<>();
		final Matcher m = FILE.matcher(assembly);
		while (m.find()) {
			final Path to = dir.resolve("Fiji.app").resolve(m.group(2)).resolve(m.group(3));
			Files.createDirectories(to.getParent());
			Files.copy(Paths.get(m.group(1)), to, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
			installed.put(m.group(1), to.toAbsolutePath());
		}
		return installed;
	}
}
