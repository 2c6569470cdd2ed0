package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.util.AtomicFiles;

class ApplyPipelineTest {

	@TempDir
	Path dir;

	/** Progress that keeps "stage: message" lines. */
	/** apply's options for correcting {@code project} with {@code result} into {@code out} (degree 5). */
	static ApplyPipeline.Options options(final Path project, final Path result, final Path out) {
		final ApplyPipeline.Options o = new ApplyPipeline.Options();
		o.project = project;
		o.model = result;
		o.out = out;
		o.degree = 5;
		return o;
	}

	static final class Recorded implements Progress {
		final List<String> lines = new ArrayList<>();

		@Override
		public void stage(final String stage, final String message) {
			lines.add(stage + ": " + message);
		}
	}

	@Test
	void warnsThroughProgressAndReportsWhatItDid() throws Exception {
		final Path project = dir.resolve("p.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 512,
			512, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("small", "b.tif", 256, 256, 0, 0, 255, 460, 3))));
		final Path result = dir.resolve("result.json");
		Files.write(result, ("{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [260, 250], " +
			"\"tile_size\": [512, 512]}}").getBytes(StandardCharsets.UTF_8));
		final Recorded p = new Recorded();
		final ApplyPipeline.Summary s = ApplyPipeline.run(options(project, result, dir.resolve("c.xml")), p);
		assertEquals(1, s.corrected.size());
		final List<String> warnings = new ArrayList<>(), apply = new ArrayList<>();
		for (final String l : p.lines) (l.startsWith("warning: ") ? warnings : apply).add(l);
		assertEquals(1, warnings.size(), p.lines.toString());
		assertTrue(warnings.get(0).matches("warning: patch \\d+ \\(small\\) is 256 x 256 px, not the model's 512 x 512; " +
			"left as it is .*"), warnings.get(0));
		assertEquals(3, apply.size(), p.lines.toString());
		assertTrue(apply.get(0).startsWith("apply: fitted lenscorrection.NonLinearTransform of degree 5"), apply.get(0));
		assertTrue(apply.get(1).startsWith("apply: corrected 1 of 2 patches"), apply.get(1));
		assertTrue(apply.get(2).startsWith("apply: render transform spec -> "), apply.get(2));
	}

	/** The warnings apply gives for a result.json whose verdict (or none) is the given JSON text. */
	private List<String> verdictWarnings(final String name, final String verdictOrNull) throws Exception {
		final Path project = dir.resolve(name + ".xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 512,
			512, 0, 0, 255, 0, 0))));
		final Path result = dir.resolve(name + ".json");
		Files.write(result, ("{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [260, 250], " +
			"\"tile_size\": [512, 512]}" + (verdictOrNull == null ? "" : ", \"verdict\": " + verdictOrNull) + "}")
				.getBytes(StandardCharsets.UTF_8));
		final Recorded p = new Recorded();
		ApplyPipeline.run(options(project, result, dir.resolve(name + "-c.xml")), p);
		final List<String> warnings = new ArrayList<>();
		for (final String l : p.lines) if (l.startsWith("warning: ")) warnings.add(l);
		return warnings;
	}

	@Test
	void warnsWhenTheVerdictIsNotApply() throws Exception {
		final List<String> w = verdictWarnings("insufficient", "{\"decision\": \"insufficient_data\", \"reasons\": [], " +
			"\"next_step\": \"acquire a 3x3 montage\"}");
		assertEquals(1, w.size(), w.toString());
		assertTrue(w.get(0).contains("verdict is \"insufficient_data\", not \"apply\"") &&
			w.get(0).contains("acquire a 3x3 montage"), w.get(0));
		assertEquals(1, verdictWarnings("none", "{\"decision\": \"no_distortion\", \"reasons\": []}").size());
		// apply, and an older result.json without a verdict: no warning
		assertEquals(List.of(), verdictWarnings("apply", "{\"decision\": \"apply\", \"reasons\": []}"));
		assertEquals(List.of(), verdictWarnings("old", null));
	}
}
