package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.io.IOException;
import java.net.URISyntaxException;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.util.Json;
import org.scijava.Context;
import org.scijava.command.CommandModule;
import org.scijava.command.CommandService;
import org.scijava.prefs.PrefService;

/**
 * The Fiji commands in real ImageJ macros: ImageJ 1.x with ImageJ2's legacy layer from ../shared/imagej-legacy
 * (skipped without it) in a child JVM ({@link ImageJMacroDriver}), as Fiji runs {@code run("...", "...")},
 * {@code runMacroFile}, {@code -macro} and {@code -batch}. One JVM runs every step that does not exit
 * ({@link #session}), two more run {@code -batch}; the montage is 2x2 tiles of 512 px, one thread, 3 folds.
 * A macro "reached the end" when its last line wrote a marker file; an aborted macro writes none.
 */
class ImageJMacroTest {

	private static final Path LEGACY = Paths.get("..", "shared", "imagej-legacy", "jars");

	/** The Maven Central part of the classpath (the README's list), found by a class of each artifact. */
	private static final String[] CENTRAL = { "ij/IJ.class", "org/scijava/Context.class",
		"org/scijava/parsington/Variable.class", "net/imglib2/RandomAccessible.class", "javassist/ClassPool.class",
		"io/github/classgraph/ClassGraph.class", "gnu/trove/map/hash/TIntObjectHashMap.class",
		"org/apache/commons/math3/util/FastMath.class", "com/google/gson/stream/JsonReader.class" };

	/** Every option other than project and out, none at its default (docs/macro.md quotes this call). */
	static final String EVERY_OPTION = "tiles=[0,1,2,3] layer=[0] model=brown threads=1 offsettolerance=60 " +
		"tilemodel=rigid upsample=true contrastthreshold=0.03 norm=190 window=12 degree=4 objective=reprojection " +
		"regularizer=none lambda=0.5 analysiswindow=55 sweepdx=[-1:1:1] sweepdy=[0:0:1] folds=3 seed=7";

	private static Path dir, project, macros;
	/** name -> the driver's outcome (the return value of runMacro / runMacroFile). */
	private static final Map<String, String> outcome = new LinkedHashMap<>();
	private static String sessionLog;
	private static String dialogResult, dialogLine;

	@BeforeAll
	static void session() throws Exception {
		assumeTrue(Files.isDirectory(LEGACY), "skipped: " + LEGACY.toAbsolutePath() + " (ImageJ2's legacy layer) " +
			"is absent");
		dir = Files.createTempDirectory(Paths.get("target").toAbsolutePath(), "imagej-macro-");
		macros = Files.createDirectories(dir.resolve("macros"));
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = 512;
		s.seed = 3;
		project = SynthPipeline.run(s).project;

		// a dialog run (inputs set as the dialog would), in this JVM: its macro line is replayed in ImageJ below
		final Context context = new Context();
		try {
			context.service(PrefService.class).clear(EstimateLensDistortionCommand.class);
			final CommandModule m = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
				"project", project.toFile(), "out", dir.resolve("dialog").toFile(), "model", "brown", "degree", 4, "threads",
				1, "folds", 3, "seed", 7L, "tileModel", "rigid").get();
			assertFalse(m.isCanceled(), String.valueOf(m.getCancelReason()));
			dialogLine = ((EstimateLensDistortionCommand) m.getCommand()).macroLine();
			dialogResult = read(dir.resolve("dialog/result.json"));
		}
		finally {
			context.dispose();
		}

		final List<String> steps = new ArrayList<>();
		steps.add("commands\tcommands");
		step(steps, "options", "runMacroFile", estimate("out=[" + out("options") + "] " + EVERY_OPTION));
		steps.add("shipped-runMacroFile\trunMacroFile\t" + shipped() + "\t" + project + "," + out("shipped-runMacroFile"));
		steps.add("shipped-macro\t-macro\t" + shipped() + "\t" + project + "," + out("shipped-macro"));
		step(steps, "bogus", "runMacroFile", estimate("out=[" + out("bogus") + "] model=bogus threads=1 folds=3"));
		step(steps, "bare", "runMacroFile", estimate("out=[" + out("bare") + "] upsample threads=1 folds=3"));
		step(steps, "typo", "runMacroFile", estimate("out=[" + out("typo") + "] modle=brown threads=1 folds=3"));
		step(steps, "noProject", "runMacroFile", "run(\"Estimate Lens Distortion...\", \"out=[" + out("noProject") +
			"] threads=1 folds=3\");");
		step(steps, "noOptions", "runMacroFile", "run(\"Estimate Lens Distortion...\");");
		step(steps, "missingFile", "runMacroFile", "run(\"Estimate Lens Distortion...\", \"project=[" + dir.resolve(
			"nothere.xml") + "] out=[" + out("missingFile") + "] threads=1 folds=3\");");
		step(steps, "noLayer", "runMacroFile", estimate("out=[" + out("noLayer") + "] layer=[7] threads=1 folds=3"));
		steps.add("subscribe\tcancelNext");
		step(steps, "cancelled", "runMacroFile", estimate("out=[" + out("cancelled") + "] threads=1 folds=3"));
		step(steps, "noOut1", "runMacroFile", estimate("threads=1 folds=3"));
		step(steps, "noOut2", "runMacroFile", estimate("threads=1 folds=3"));
		step(steps, "replay", "runMacroFile", dialogLine.replace("out=[" + dir.resolve("dialog") + "]", "out=[" + out(
			"replay") + "]"));
		step(steps, "applyNoOut", "runMacroFile", "run(\"Apply Lens Correction to TrakEM2 Project...\", \"project=[" +
			project + "] model=[" + dir.resolve("out/options/result.json") + "]\");");
		step(steps, "applyNoModel", "runMacroFile", "run(\"Apply Lens Correction to TrakEM2 Project...\", \"project=[" +
			project + "] out=[" + dir.resolve("applyNoModel.xml") + "]\");");
		step(steps, "synthNoOut", "runMacroFile", "run(\"Make Synthetic Montage...\", \"tile=64 layout=2x1\");");
		final Path stepsFile = dir.resolve("steps.txt"), results = dir.resolve("results.txt");
		Files.write(stepsFile, steps, StandardCharsets.UTF_8);
		final Child c = child("session", "steps", stepsFile.toString(), results.toString());
		sessionLog = c.stdout + c.stderr;
		assertEquals(0, c.status, sessionLog);
		for (final String line : Files.readAllLines(results, StandardCharsets.UTF_8)) {
			final String[] f = line.split("\t", 2);
			outcome.put(f[0], f[1]);
		}
		assertEquals(steps.size(), outcome.size(), "every step ran:\n" + sessionLog);
	}

	@AfterAll
	static void removeTheMontageAndOutputs() throws IOException {
		if (dir == null) return;
		try (java.util.stream.Stream<Path> files = Files.walk(dir)) {
			files.sorted(java.util.Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
		}
	}

	/** The three commands are in ImageJ's command table under their labels. */
	@Test
	void theCommandsAreInImageJsCommandTable() {
		final String table = outcome.get("commands");
		for (final String c : new String[] {
			"Estimate Lens Distortion... -> command:org.overlaplens.fiji.EstimateLensDistortionCommand;",
			"Apply Lens Correction to TrakEM2 Project... -> command:org.overlaplens.fiji.ApplyLensCorrectionCommand;",
			"Make Synthetic Montage... -> command:org.overlaplens.fiji.SynthesizeMontageCommand;" })
			assertTrue(table.contains(c), c + " in " + table);
	}

	/** Each option of the documented macro line reaches the command: result.json's options say so. */
	@Test
	void everyMacroOptionReachesTheCommand() throws IOException {
		reachedEnd("options");
		final Map<?, ?> o = (Map<?, ?>) ((Map<?, ?>) Json.read(out("options").resolve("result.json"))).get("options");
		// as util.Json reads them: numbers are doubles, tiles a list of indices
		final String[][] expected = { { "tiles", "[0, 1, 2, 3]" }, { "layer", "0.0" }, { "model", "brown" }, {
			"offset_tolerance", "60.0" }, { "tile_model", "rigid" }, { "upsample", "true" }, { "contrast_threshold",
				"0.03" }, { "norm", "190.0" }, { "window", "12.0" }, { "degree", "4.0" }, { "objective", "reprojection" }, {
					"regularizer", "none" }, { "lambda", "0.5" }, { "analysis_window", "55.0" }, { "folds", "3.0" }, { "seed",
						"7.0" }, { "sweep_dx", "-1:1:1" }, { "sweep_dy", "0:0:1" } };
		for (final String[] e : expected)
			assertEquals(e[1], String.valueOf(o.get(e[0])), e[0] + " in " + o);
		final Map<?, ?> run = (Map<?, ?>) Json.read(out("options").resolve("run.json"));
		assertEquals("1.0", String.valueOf(run.get("threads")), "threads in run.json");
	}

	/** The shipped macro (target/fiji's Estimate_Lens_Distortion_Macro.ijm) through runMacroFile and -macro. */
	@Test
	void theShippedMacroRunsThroughRunMacroFileAndMacro() {
		for (final String name : new String[] { "shipped-runMacroFile", "shipped-macro" }) {
			assertTrue(Files.isRegularFile(out(name).resolve("result.json")), name + ":\n" + sessionLog);
			assertTrue(Files.isRegularFile(out(name).resolve("report.html")), name);
		}
	}

	/** A bad value, an unknown option, a missing parameter, failed runs, a cancelled run: the macro stops. */
	@Test
	void everyFailureAbortsTheMacroWithItsOneLineMessage() {
		final String[][] cases = { { "bogus", "model 'bogus': expected one of" }, { "bare",
			"upsample: give it a value, upsample=true or upsample=false" }, { "typo",
			"modle: no such option of this command (one of: " }, { "noProject", "project is required" }, { "noOptions",
				"project is required" }, { "missingFile",
				"nothere.xml: cannot read" }, { "noLayer", "7" }, { "cancelled", "cancel" }, { "applyNoModel",
					"model is required" }, { "synthNoOut", "out is required" } };
		for (final String[] c : cases) {
			assertFalse(Files.exists(marker(c[0])), c[0] + ": the line after the failed call ran");
			final String step = sessionLog.substring(sessionLog.indexOf("driver: step " + c[0] + "\n"));
			final String log = step.substring(0, step.indexOf("driver: step ", 1) < 0 ? step.length() : step.indexOf(
				"driver: step ", 1));
			assertTrue(log.lines().anyMatch(l -> l.startsWith("[ERROR] Overlap Lens: ") && l.contains(c[1])), c[0] +
				": the one-line message:\n" + log);
			assertTrue(log.lines().anyMatch(l -> l.startsWith("Macro Error: Overlap Lens: ") && l.contains(c[1])), c[0] +
				": ImageJ's macro error:\n" + log);
		}
		assertFalse(Files.exists(out("cancelled").resolve("result.json")), "a cancelled run leaves no result.json");
		assertFalse(Files.exists(out("noLayer").resolve("result.json")));
	}

	/** No out: a new folder beside the project each time, said in the log, never over the earlier one. */
	@Test
	void noOutWritesBesideTheProjectWithoutOverwriting() throws IOException {
		reachedEnd("noOut1");
		reachedEnd("noOut2");
		final Path first = project.resolveSibling("project-lens"), second = project.resolveSibling("project-lens-2");
		assertTrue(Files.isRegularFile(first.resolve("result.json")), sessionLog);
		assertTrue(Files.isRegularFile(second.resolve("result.json")), sessionLog);
		assertTrue(sessionLog.contains("no output folder given (out); writing to " + first), sessionLog);
		assertTrue(sessionLog.contains("no output folder given (out); writing to " + second), sessionLog);
		reachedEnd("applyNoOut");
		assertTrue(Files.isRegularFile(project.resolveSibling("project-corrected.xml")), sessionLog);
	}

	/** The macro recorder's line of a dialog run (macroLine) replays in ImageJ to the same result.json. */
	@Test
	void theRecordedLineOfADialogRunReplaysToTheSameResult() throws IOException {
		reachedEnd("replay");
		assertTrue(dialogLine.startsWith("run(\"Estimate Lens Distortion...\", \"project=["), dialogLine);
		assertEquals(dialogResult, read(out("replay").resolve("result.json")), dialogLine);
	}

	/** -batch: the shipped macro exits 0; a failed call exits 1 with the one-line message on stderr. */
	@Test
	void batchExitsZeroOnSuccessAndNonZeroOnFailure() throws Exception {
		final Child ok = child("batch-ok", "-batch", shipped().toString(), project + "," + out("batch-ok"));
		assertEquals(0, ok.status, ok.stdout + ok.stderr);
		assertTrue(Files.isRegularFile(out("batch-ok").resolve("result.json")), ok.stderr);
		final Path failing = macro("batch-bogus", estimate("out=[" + out("batch-bogus") + "] model=bogus threads=1"));
		final Child bad = child("batch-bogus", "-batch", failing.toString(), "");
		assertEquals(MacroAbort.EXIT_FAILED, bad.status, bad.stdout + bad.stderr);
		assertTrue(bad.stderr.contains("[ERROR] Overlap Lens: model 'bogus': expected one of"), bad.stderr);
		assertFalse(Files.exists(marker("batch-bogus")), "the macro went on after the failed call");
		assertFalse(bad.stdout.contains("driver: processArgs returned"), "exited inside the macro");
	}

	// --- helpers

	private static String estimate(final String options) {
		return "run(\"Estimate Lens Distortion...\", \"project=[" + project + "] " + options + "\");";
	}

	private static Path out(final String name) {
		return dir.resolve("out").resolve(name);
	}

	private static Path marker(final String name) {
		return dir.resolve("reached-" + name);
	}

	/** A macro file: the call, then a line that marks that the macro went on. */
	private static Path macro(final String name, final String call) throws IOException {
		final Path m = macros.resolve(name + ".ijm");
		Files.write(m, Arrays.asList(call, "File.saveString(\"reached\", \"" + marker(name) + "\");"),
			StandardCharsets.UTF_8);
		return m;
	}

	private static void step(final List<String> steps, final String name, final String kind, final String call)
		throws IOException
	{
		steps.add(name + "\t" + kind + "\t" + macro(name, call) + "\t");
	}

	private static void reachedEnd(final String name) {
		assertTrue(Files.exists(marker(name)), name + " went to its end (" + outcome.get(name) + "):\n" + sessionLog);
	}

	/** The shipped macro's source (the pom copies it to target/fiji/scripts/Plugins/Overlap_Lens/). */
	private static Path shipped() {
		return Paths.get("scripts", "estimate.ijm").toAbsolutePath();
	}

	private static String read(final Path p) throws IOException {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}

	private static final class Child {

		int status;
		String stdout, stderr;
	}

	/** The driver in a fresh JVM: the legacy jars plus the README's Maven Central artifacts plus our classes. */
	private static Child child(final String name, final String... args) throws Exception {
		final List<String> cp = new ArrayList<>();
		try (java.util.stream.Stream<Path> jars = Files.list(LEGACY)) {
			jars.filter(p -> p.toString().endsWith(".jar")).sorted().forEach(p -> cp.add(p.toAbsolutePath().toString()));
		}
		for (final String resource : CENTRAL)
			cp.add(origin(resource));
		cp.add(Paths.get("target", "classes").toAbsolutePath().toString());
		cp.add(Paths.get("target", "test-classes").toAbsolutePath().toString());
		final Path ijDir = Files.createDirectories(dir.resolve("imagej-" + name).resolve("plugins")).getParent();
		final List<String> cmd = new ArrayList<>(Arrays.asList(Paths.get(System.getProperty("java.home"), "bin", "java")
			.toString(), "-Xmx1g", "-Djava.awt.headless=true", "-Dimagej.dir=" + ijDir, "-Dij.dir=" + ijDir,
			"-Djava.util.prefs.userRoot=" + dir.resolve("prefs-" + name), "-XX:+UnlockDiagnosticVMOptions",
			"-XX:-BytecodeVerificationRemote", "-cp", String.join(File.pathSeparator, cp), ImageJMacroDriver.class
				.getName()));
		cmd.addAll(Arrays.asList(args));
		final ProcessBuilder pb = new ProcessBuilder(cmd);
		final Path o = dir.resolve(name + ".stdout"), e = dir.resolve(name + ".stderr");
		pb.redirectOutput(o.toFile()).redirectError(e.toFile());
		final Process p = pb.start();
		if (!p.waitFor(5, TimeUnit.MINUTES)) {
			p.destroyForcibly();
			throw new AssertionError(name + ": the ImageJ JVM did not finish in 5 minutes");
		}
		final Child c = new Child();
		c.status = p.exitValue();
		c.stdout = read(o);
		c.stderr = read(e);
		return c;
	}

	/** The jar (or folder) the class path resource comes from. */
	private static String origin(final String resource) throws URISyntaxException {
		final URL u = ImageJMacroTest.class.getClassLoader().getResource(resource);
		assertNotNull(u, resource + " on the test class path (a test-scoped dependency in the pom)");
		String s = u.toString();
		if (s.startsWith("jar:")) s = s.substring(4, s.indexOf("!/"));
		else s = s.substring(0, s.length() - resource.length());
		return Paths.get(new java.net.URI(s)).toString();
	}
}
