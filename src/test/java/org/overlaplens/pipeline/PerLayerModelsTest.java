package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.trakem2.CoordinateTransforms;
import org.overlaplens.trakem2.NonLinearTransformFit;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;

/** apply --per-layer: the differing layer gets its own model, every other layer the pooled one. */
class PerLayerModelsTest {

	@TempDir
	Path dir;
	Path project, pooled;
	final StringWriter log = new StringWriter();
	static final RadialDivisionModel POOLED = RadialDivisionModel.exact(640, 480, 5e-8, 330, 250),
		OWN = RadialDivisionModel.exact(640, 480, 2e-7, 300, 260);

	/** Two layers (z = 0, 1) of two 640 x 480 patches: the creator's one layer, copied with new oids. */
	@BeforeEach
	void setUp() throws Exception {
		project = dir.resolve("project.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 640, 480, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 640, 480, 0, 0, 255, 580, 0))));
		final String xml = new String(Files.readAllBytes(project), StandardCharsets.UTF_8);
		final int from = xml.indexOf("\t\t<t2_layer "), to = xml.indexOf("</t2_layer>") + "</t2_layer>\n".length();
		final Matcher m = Pattern.compile("oid=\"(\\d+)\"").matcher(xml.substring(from, to).replace("z=\"0.0\"", "z=\"1.0\""));
		final StringBuffer copy = new StringBuffer();
		while (m.find()) m.appendReplacement(copy, "oid=\"" + (Integer.parseInt(m.group(1)) + 100) + "\"");
		m.appendTail(copy);
		Files.write(project, (xml.substring(0, to) + copy + xml.substring(to)).getBytes(StandardCharsets.UTF_8));
		assertEquals(2, TrakEM2ProjectReader.read(project).layers().size(), "the test's project");
		pooled = dir.resolve("lens/result.json");
		write(pooled, POOLED, Collections.singletonList(1.0));
		write(dir.resolve("lens/layer-1/result.json"), OWN, null);
		write(dir.resolve("lens/layer-0/result.json"), RadialDivisionModel.exact(640, 480, 1e-7, 320, 240), null);
	}

	private static void write(final Path file, final RadialDivisionModel m, final List<Double> differing)
		throws Exception
	{
		final Map<String, Object> model = new LinkedHashMap<>();
		model.put("type", "division");
		model.put("K", m.reportValues()[0]);
		model.put("center", Arrays.asList(m.reportValues()[1], m.reportValues()[2]));
		model.put("tile_size", Arrays.asList(640.0, 480.0));
		final Map<String, Object> root = new LinkedHashMap<>();
		root.put("model", model);
		if (differing != null) root.put("layers_differing", differing);
		Files.createDirectories(file.getParent());
		Files.write(file, Json.write(root).getBytes(StandardCharsets.UTF_8));
	}

	private TrakEM2Project apply(final boolean perLayer, final String name) {
		return apply(perLayer, false, name);
	}

	private TrakEM2Project apply(final boolean perLayer, final boolean allowDiffering, final String name) {
		final Path out = dir.resolve(name);
		final ApplyPipeline.Options o = ApplyPipelineTest.options(project, pooled, out);
		o.perLayer = perLayer;
		o.allowDifferingLayers = allowDiffering;
		ApplyPipeline.run(o, Progress.lines(new PrintWriter(log, true)));
		return TrakEM2ProjectReader.read(out);
	}

	private static double error(final TrakEM2Patch patch, final RadialDivisionModel truth) {
		// written without its affine part, as every correction (issue 25)
		return NonLinearTransformFit.error(CoordinateTransforms.toPointMap(patch.transforms.get(0)), AffineFreeCorrection
			.of(truth, 640, 480), 640, 480)[0];
	}

	@Test
	void theDifferingLayerGetsItsOwnModel() {
		final TrakEM2Project p = apply(true, "per-layer.xml");
		for (final TrakEM2Layer l : p.layers()) for (final TrakEM2Patch patch : l.patches()) {
			assertEquals(1, patch.transforms.size());
			final RadialDivisionModel want = l.z == 1 ? OWN : POOLED, other = l.z == 1 ? POOLED : OWN;
			assertTrue(error(patch, want) < 0.01, "z " + l.z + " patch " + patch.oid + ": " + error(patch, want));
			assertTrue(error(patch, other) > 1, "z " + l.z + " patch " + patch.oid + " is not the other model");
		}
		assertTrue(log.toString().contains("layers with their own model: 1 ("), log.toString());
		// --allow-differing-layers: every layer gets the pooled model (layer-0/result.json is never read)
		for (final TrakEM2Patch patch : apply(false, true, "pooled.xml").patches())
			assertTrue(error(patch, POOLED) < 0.01, patch.oid);
	}

	/** issue 27: the pooled model on a layer that differs from it is refused in one line unless asked for. */
	@Test
	void thePooledModelOnADifferingLayerIsRefusedUnlessAsked() throws Exception {
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> apply(false, "refused.xml"));
		assertEquals(pooled + ": is a pooled model, and its \"layers_differing\" names layer z=1 of project.xml, " +
			"whose lens differs from the pooled one; apply would mis-correct it: pass --per-layer to correct it with its " +
			"own model (layer-1/result.json), or --allow-differing-layers to put the pooled model on it anyway",
			e.getMessage());
		assertTrue(!Files.exists(dir.resolve("refused.xml")));
		// undistort: the same refusal (it has no --per-layer)
		final OverlapLensException u = assertThrows(OverlapLensException.class, () -> UndistortPipeline.run(UndistortPipelineTest.options(project, pooled, dir.resolve("undistorted"),
			org.overlaplens.resample.StripResampler.Interpolation.BILINEAR, 1),
			Progress.NONE));
		assertTrue(u.getMessage().contains("undistort would mis-correct it: use the layer's own model (layer-1/result.json)" +
			", or pass --allow-differing-layers"), u.getMessage());
		// a layer that is not in the project, or none differing: no refusal
		write(pooled, POOLED, Arrays.asList(7.0));
		apply(false, "other-layer.xml");
		write(pooled, POOLED, Collections.<Double> emptyList());
		apply(false, "none.xml");
	}

	@Test
	void refusesAResultWithoutLayersAndAMissingLayerResult() throws Exception {
		write(pooled, POOLED, null);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> apply(true, "x.xml"));
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("--per-layer needs") && e.getMessage().contains("result.json"), e.getMessage());
		write(pooled, POOLED, Arrays.asList(0.0, 2.0));
		Files.delete(dir.resolve("lens/layer-0/result.json"));
		final OverlapLensException m = assertThrows(OverlapLensException.class, () -> apply(true, "y.xml"));
		assertTrue(m.getMessage().contains("layer-0") && m.getMessage().contains("is missing"), m.getMessage());
		assertTrue(!Files.exists(dir.resolve("y.xml")), "no half-written output");
	}
}
