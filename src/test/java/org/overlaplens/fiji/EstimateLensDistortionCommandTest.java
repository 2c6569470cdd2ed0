package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.cli.EstimateCommand;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.ModelChoice;
import org.overlaplens.fit.Objective;
import org.overlaplens.fit.Regularizer;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.sift.FeatureSource;
import org.overlaplens.util.Choices;
import org.overlaplens.util.Json;
import org.scijava.Context;
import org.scijava.ItemVisibility;
import org.scijava.app.event.StatusEvent;
import org.scijava.command.CommandInfo;
import org.scijava.command.CommandModule;
import org.scijava.command.CommandService;
import org.scijava.event.EventHandler;
import org.scijava.event.EventService;
import org.scijava.module.Module;
import org.scijava.module.ModuleItem;
import org.scijava.module.ModuleService;
import org.scijava.prefs.PrefService;

import picocli.CommandLine;
import picocli.CommandLine.Model.OptionSpec;

class EstimateLensDistortionCommandTest {

	/** Command-line options that are no estimate option (the output folder is {@code out} in Fiji too). */
	private static final Set<String> CLI_ONLY = new HashSet<>(Arrays.asList("--debug", "--help", "--version", "--list-tiles",
		// --model smooth takes its weight from the spatial cross-validation in Fiji; the weight by hand is the CLI's
		"--bending-lambda",
		// a stray tile is left out with a warning in Fiji; the refusal instead is the CLI's (the Fiji command, its
		// macro line and the headless scripts would all have to carry it)
		"--strict",
		// every layer, pooled: the command line's and the Spark job's (the Fiji command runs one layer)
		"--all-layers"));

	private Context context;

	@BeforeEach
	void start() {
		context = new Context();
		// the method's knobs are remembered (java.util.prefs, under target/ for tests): start each test clean
		context.service(PrefService.class).clear(EstimateLensDistortionCommand.class);
	}

	@AfterEach
	void stop() {
		context.dispose();
	}

	private CommandInfo info() {
		return context.service(CommandService.class).getCommand(EstimateLensDistortionCommand.class);
	}

	/** Every option of the command line's estimate is a parameter here, named as in EstimateOptions. */
	@Test
	void hasEveryOptionOfTheCommandLineUnderItsOptionsModelName() {
		final CommandInfo info = info();
		assertNotNull(info, "discovered through the annotation index");
		assertEquals("Plugins>Transform>Overlap Lens>Estimate Lens Distortion...", info.getMenuPath().getMenuString()
			.replace(" > ", ">"));
		final CommandLine cl = new CommandLine(new EstimateCommand());
		final List<String> missing = new ArrayList<>();
		for (final OptionSpec o : cl.getCommandSpec().options()) {
			final String flag = o.longestName();
			if (CLI_ONLY.contains(flag)) continue;
			final String name = OptionNames.camel(flag.substring(2));
			if (info.getInput(name) == null) missing.add(flag + " (" + name + ")");
		}
		assertEquals(Collections.emptyList(), missing, "estimate options without a Fiji parameter: add them to the " +
			"command, or list a CLI-only one in CLI_ONLY");
		assertNotNull(info.getInput("project"));
	}

	/** Each visible field has a label, a tooltip and, where numeric, bounds; everyday fields come first. */
	@Test
	void everyFieldIsDescribedAndTheEverydayOnesComeFirst() {
		final List<String> order = new ArrayList<>();
		for (final ModuleItem<?> in : info().inputs()) {
			if (in.getVisibility() == ItemVisibility.MESSAGE || in.getName().matches("context|status|log|ui|tasks"))
				continue;
			order.add(in.getName());
			assertNotNull(in.getLabel(), in.getName());
			assertTrue(in.getDescription() != null && in.getDescription().length() > 10, in.getName() + " has a tooltip");
			final Class<?> t = in.getType();
			if ((t == int.class || t == double.class) && !in.getName().equals("lambda")) {
				assertNotNull(in.getMinimumValue(), in.getName() + " min");
				assertNotNull(in.getMaximumValue(), in.getName() + " max");
			}
		}
		assertEquals(Arrays.asList("project", "out", "tiles", "layer", "model", "threads"), order.subList(0, 6));
		assertTrue(order.indexOf("objective") > order.indexOf("offsetTolerance"), "method reproduction after matching");
	}

	/** The fields of one project are never remembered: a later run without them must not reuse them. */
	@Test
	void projectSpecificFieldsAreNotRemembered() {
		for (final String name : new String[] { "project", "out", "tiles", "layer" })
			assertFalse(info().getInput(name).isPersisted(), name);
		assertTrue(info().getInput("model").isPersisted(), "the method's knobs are remembered, as SciJava does");
	}

	/** The choices an annotation must spell out are the options model's words, in its order. */
	@Test
	void choicesAreTheEnumsWords() {
		final CommandInfo info = info();
		assertEquals(Choices.labels(ModelChoice.values()), info.getInput("model").getChoices());
		assertEquals(Choices.labels(Objective.values()), info.getInput("objective").getChoices());
		assertEquals(Choices.labels(Regularizer.values()), info.getInput("regularizer").getChoices());
		final List<String> tileModels = new ArrayList<>(Choices.labels(TilePlacement.values()));
		tileModels.add(FitOptions.TILE_MODEL_AUTO);
		assertEquals(tileModels, info.getInput("tileModel").getChoices());
		assertEquals(Choices.labels(FeatureSource.values()), info.getInput("features").getChoices());
	}

	/** tiles takes what --tiles takes: indices, oid:N and file names, read the same way. */
	@Test
	void tilesAreReadAsOnTheCommandLine(@TempDir final Path dir) throws Exception {
		final Path project = dir.resolve("p.xml"), out = dir.resolve("out");
		for (final String tiles : new String[] { "3, 1,0", "oid:17,tile_r1_c2.tif,2" }) {
			final Module module = context.service(ModuleService.class).createModule(info());
			module.setInput("project", project.toFile());
			module.setInput("out", out.toFile());
			module.setInput("tiles", tiles);
			final EstimateOptions fiji = ((EstimateLensDistortionCommand) ((CommandModule) module).getCommand())
				.options();
			final CommandLine cl = new CommandLine(new EstimateCommand());
			cl.parseArgs(project.toString(), "--out", out.toString(), "--tiles", tiles.replace(" ", ""));
			final EstimateOptions cli = ((EstimateCommand) cl.getCommand()).options();
			assertEquals(cli.toMap(), fiji.toMap(), tiles);
			assertEquals(java.util.Arrays.toString(cli.tiles), java.util.Arrays.toString(fiji.tiles), tiles);
			assertEquals(cli.tileNames, fiji.tileNames, tiles);
		}
	}

	/** A macro or dialog that leaves an option out means what the command line means without it. */
	@Test
	void defaultsGiveTheCommandLinesOptions(@TempDir final Path dir) throws Exception {
		final Path project = dir.resolve("p.xml"), out = dir.resolve("out");
		final Module module = context.service(ModuleService.class).createModule(info());
		module.setInput("project", project.toFile());
		module.setInput("out", out.toFile());
		final EstimateLensDistortionCommand command = (EstimateLensDistortionCommand) ((CommandModule) module)
			.getCommand();
		final EstimateOptions fiji = command.options();

		final CommandLine cl = new CommandLine(new EstimateCommand());
		cl.parseArgs(project.toString(), "--out", out.toString());
		final EstimateOptions cli = ((EstimateCommand) cl.getCommand()).options();

		assertEquals(cli.toMap(), fiji.toMap());
		assertEquals(cli.threads, fiji.threads);
		assertEquals(cli.project, fiji.project);
		assertEquals(cli.outDir, fiji.outDir);
		// what the map does not show: every field of the fit's and SIFT's options
		for (final Object[] pair : new Object[][] { { cli.fit, fiji.fit }, { cli.sift, fiji.sift } })
			for (final Field f : pair[0].getClass().getFields())
				if (!Modifier.isStatic(f.getModifiers())) assertEquals(f.get(pair[0]), f.get(pair[1]), f.getName());
		assertEquals(new EstimateOptions().toMap(), fiji.toMap(), "and both are the options model's");
		// the line that repeats the run is a macro call with absolute paths, pasted as it is
		final String line = command.macroLine();
		assertTrue(line.startsWith("run(\"Estimate Lens Distortion...\", \"project=[" + project.toAbsolutePath() +
			"] out=[" + out.toAbsolutePath() + "]"), line);
		assertTrue(line.endsWith("\");") && !line.startsWith("'"), line);
	}

	@Test
	void errorsNameTheParameterAsFijiCallsIt(@TempDir final Path dir) throws Exception {
		final CommandModule m = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", dir.resolve("p.xml").toFile(), "out", dir.resolve("out").toFile(), "model", "fisheye").get();
		assertTrue(m.isCanceled(), "refused");
		assertTrue(m.getCancelReason().startsWith("model 'fisheye': expected one of division, division2"), m
			.getCancelReason());
		for (final Object[] c : new Object[][] { { "folds", 1, "folds must be 2..100" }, { "offsetTolerance", 5000.0,
			"offsetTolerance 5000 is too large" }, { "sweepDx", "-5:5:5", "sweepDx and sweepDy go together" },
			{ "features", "mpicbg", "features mpicbg: mpicbg is not on the classpath (it ships with Fiji" } }) {
			final CommandModule f = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
				"project", dir.resolve("p.xml").toFile(), "out", dir.resolve("out").toFile(), "model", "division",
				c[0], c[1]).get();
			assertTrue(f.isCanceled(), "refused " + c[0]);
			assertTrue(f.getCancelReason().startsWith((String) c[2]), f.getCancelReason());
			assertFalse(f.getCancelReason().contains("--"), f.getCancelReason());
			context.service(PrefService.class).clear(EstimateLensDistortionCommand.class);
		}
	}

	/**
	 * A run with tiles, then one without on the same 3-tile montage: the second uses all three (the tiles of
	 * the first run are not remembered), and both write result.json, corrected.xml and report.html; the
	 * status bar counts the tiles.
	 */
	@Test
	void aRunWithoutTilesUsesAllTilesAfterARunWithTiles(@TempDir final Path dir) throws Exception {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = 768;
		s.columns = 3;
		s.rows = 1;
		s.offsetError = 3;
		final File project = SynthPipeline.run(s).project.toFile();
		final List<String> status = Collections.synchronizedList(new ArrayList<>());
		final Object listener = new Object() {

			@EventHandler
			void onStatus(final StatusEvent e) {
				status.add(e.getStatusMessage() + " @" + e.getProgressValue() + "/" + e.getProgressMaximum());
			}
		};
		context.service(EventService.class).subscribe(listener);

		final File first = dir.resolve("two").toFile(), second = dir.resolve("all").toFile();
		final CommandModule a = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", project, "out", first, "tiles", "0,1", "threads", 1).get();
		assertFalse(a.isCanceled(), String.valueOf(a.getCancelReason()));
		assertEquals(2, tilesUsed(first));
		assertTrue(status.stream().anyMatch(x -> x.startsWith("Overlap Lens [features 2/2, ") && x.endsWith("@2/2")),
			String.join("\n", status));

		final CommandModule b = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", project, "out", second, "threads", 1).get();
		assertFalse(b.isCanceled(), String.valueOf(b.getCancelReason()));
		assertEquals(3, tilesUsed(second), "tiles of the earlier run are not remembered");
		for (final String f : new String[] { "result.json", "corrected.xml", "report.html" })
			assertTrue(new File(second, f).isFile(), f);
		final String json = new String(Files.readAllBytes(new File(second, "result.json").toPath()),
			StandardCharsets.UTF_8);
		assertTrue(json.contains("\"type\": \"division\""), "the CLI's defaults");
	}

	@SuppressWarnings("unchecked")
	private static int tilesUsed(final File out) {
		final Map<String, Object> root = (Map<String, Object>) Json.read(new File(out, "result.json").toPath());
		return ((List<Object>) ((Map<String, Object>) root.get("input")).get("tiles")).size();
	}

	/** Cancel while SIFT runs: the run stops before the next tile, leaving no result.json or corrected.xml. */
	@Test
	void cancelDuringSiftLeavesNoResult(@TempDir final Path dir) throws Exception {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = 512;
		s.offsetError = 3;
		final File project = SynthPipeline.run(s).project.toFile(), out = dir.resolve("lens").toFile();
		final Module module = context.service(ModuleService.class).createModule(info());
		module.setInput("project", project);
		module.setInput("out", out);
		module.setInput("threads", 1);
		final List<String> seen = Collections.synchronizedList(new ArrayList<>());
		final Object listener = new Object() {

			@EventHandler
			void onStatus(final StatusEvent e) {
				final String m = e.getStatusMessage();
				if (m == null) return;
				seen.add(m);
				// the first tile is done: stop (as Fiji's task list or Esc would)
				if (m.startsWith("Overlap Lens [features 1/4")) ((CommandModule) module).cancel("stop");
			}
		};
		context.service(EventService.class).subscribe(listener);
		context.service(ModuleService.class).run(module, true).get();
		assertTrue(((CommandModule) module).isCanceled());
		assertTrue(((CommandModule) module).getCancelReason().startsWith("cancelled"), ((CommandModule) module)
			.getCancelReason());
		assertFalse(seen.stream().anyMatch(m -> m.startsWith("Overlap Lens [features 2/4")), String.join("\n", seen));
		assertFalse(new File(out, "result.json").exists());
		assertFalse(new File(out, "corrected.xml").exists());
		assertTrue(new File(out, "error.txt").isFile(), "says why");
	}

	@Test
	void badProjectCancelsWithOneLineNamingTheFile(@TempDir final Path dir) throws Exception {
		final Path bad = dir.resolve("broken.xml");
		Files.write(bad, "<not a trakem2 project".getBytes("ISO-8859-1"));
		final File out = dir.resolve("out").toFile();
		final CommandModule m = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", bad.toFile(), "out", out).get();
		assertTrue(m.isCanceled(), "refused");
		assertTrue(m.getCancelReason().contains("broken.xml"), m.getCancelReason());
		assertTrue(!m.getCancelReason().contains("\n"), "one line");
		assertTrue(!new File(out, "result.json").exists());
	}

	/**
	 * scripts/headless.sh and scripts/estimate.ijm pass every parameter (so a headless run never takes a value
	 * remembered from a dialog), each with the command's default, which is the command line's.
	 */
	@Test
	void scriptsPassEveryParameterWithTheDefault() throws Exception {
		final Module module = context.service(ModuleService.class).createModule(info());
		final Map<String, String> defaults = new java.util.TreeMap<>();
		for (final ModuleItem<?> in : info().inputs()) {
			final String n = in.getName();
			if (in.getVisibility() == ItemVisibility.MESSAGE || n.matches("context|status|log|ui|tasks|project|out|prior"))
				continue;
			defaults.put(n, String.valueOf(module.getInput(n)));
		}
		// an unset file, given as empty: were it left out, SciJava's file preprocessor would ask for that one
		// last file in a dialog, and headless cancel the run without a word
		defaults.put("prior", "");
		final String sh = new String(Files.readAllBytes(Path.of("scripts", "headless.sh")), StandardCharsets.UTF_8);
		final java.util.regex.Matcher block = java.util.regex.Pattern.compile("declare -A p=\\(([^)]*)\\)").matcher(sh);
		assertTrue(block.find(), "headless.sh declares its parameters");
		final Map<String, String> script = new java.util.TreeMap<>();
		final java.util.regex.Matcher kv = java.util.regex.Pattern.compile("\\[(\\w+)\\]=(\"[^\"]*\"|\\S+)").matcher(block
			.group(1));
		while (kv.find()) script.put(kv.group(1), kv.group(2).replace("\"", ""));
		assertEquals(defaults.keySet(), script.keySet(), "headless.sh passes every parameter");
		for (final String n : defaults.keySet()) assertSame(n, defaults.get(n), script.get(n), "headless.sh");

		final String ijm = new String(Files.readAllBytes(Path.of("scripts", "estimate.ijm")), StandardCharsets.UTF_8);
		final java.util.regex.Matcher run = java.util.regex.Pattern.compile("run\\(\"Estimate Lens Distortion...\", ((?:\"[^\"]*\"\\s*\\+?\\s*)+)\\)")
			.matcher(ijm.replaceAll("\\+ *project *\\+|\\+ *out *\\+", "+"));
		assertTrue(run.find(), "estimate.ijm runs the command");
		final String options = run.group(1).replaceAll("\"\\s*\\+?\\s*\"?", "");
		final Map<String, String> macro = new java.util.TreeMap<>();
		final java.util.regex.Matcher mv = java.util.regex.Pattern.compile("(\\w+)=(\\[[^\\]]*\\]|\\S+)").matcher(options);
		while (mv.find()) macro.put(mv.group(1), mv.group(2).replaceAll("^\\[|\\]$", ""));
		// booleans too (upsample=false): ImageJ2's macro layer ignores a bare key, and one left out is remembered
		for (final String n : defaults.keySet())
			assertSame(n, defaults.get(n), macro.get(n.toLowerCase(java.util.Locale.ROOT)), "estimate.ijm");
	}

	private static void assertSame(final String name, final String expected, final String actual, final String where) {
		assertNotNull(actual, where + " passes " + name);
		if (expected.matches("-?[0-9.eE+-]+") && actual.matches("-?[0-9.eE+-]+")) assertEquals(Double.parseDouble(
			expected), Double.parseDouble(actual), 0, where + ": " + name);
		else assertEquals(expected, actual, where + ": " + name);
	}
}
