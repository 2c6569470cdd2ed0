package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Json;

/**
 * estimate --all-layers on one machine: each layer into DIR/layer-Z/, one model pooled over the layers from what
 * each layer's run found (the pooled matches.csv is the layers' own rows, ids made "Z/oid"), a layer with another
 * lens left out of the pool; the same for render tile specs (one layer per z); option conflicts refused before
 * the folder is touched; a missing image of one layer is one line naming it.
 */
class AllLayersEstimateTest {

	static final int TILE = 512;

	@TempDir
	static Path dir;

	/** z = 0, 1: two montages of one camera; z = 2: the first montage's specimen through another lens. */
	static Path project;
	static Path out;
	static AllLayersEstimate.Result result;
	static final List<String> log = Collections.synchronizedList(new ArrayList<>());

	@BeforeAll
	static void run() throws Exception {
		project = LayeredMontage.make(dir, "layers.xml", TILE, new long[] { 21, 22, 21 }, new boolean[] { false, false,
			true });
		out = dir.resolve("all");
		result = new AllLayersEstimate(options(project, out), progress()).run();
	}

	static EstimateOptions options(final Path project, final Path out) {
		final EstimateOptions o = new EstimateOptions();
		o.project = project;
		o.outDir = out;
		o.threads = 2;
		o.allLayers = true;
		return o;
	}

	static Progress progress() {
		return new Progress() {
			@Override
			public void stage(final String stage, final String message) {
				log.add(stage + ": " + message);
			}
		};
	}

	@Test
	void eachLayerIntoItsFolderAndOneModelPooledOverTheLayersThatAgree() throws Exception {
		assertEquals(3, result.layers.size());
		for (final String f : new String[] { "result.json", "matches.csv", "lens_by_layer.csv", "lens_by_layer.png" })
			assertTrue(Files.exists(out.resolve(f)), f);
		assertFalse(Files.exists(out.resolve("error.txt")), "error.txt");
		final Map<String, Object> pooled = json(out.resolve("result.json"));
		// the changed layer is found, and left out of the pool
		assertEquals(Arrays.asList(2.0), pooled.get("layers_differing"), pooled.get("layers_differing").toString());
		assertEquals(Arrays.asList(2.0), pooled.get("layers_left_out"));
		final List<?> layers = (List<?>) pooled.get("layers");
		assertEquals(3, layers.size());
		final StringBuilder expected = new StringBuilder();
		for (int z = 0; z < 3; z++) {
			final Path layer = out.resolve(AllLayersEstimate.layerFolder(z));
			assertEquals("layer-" + z, ((Map<?, ?>) layers.get(z)).get("folder"));
			assertEquals((double) z, ((Number) ((Map<?, ?>) json(layer.resolve("result.json")).get("input")).get(
				"layer_z")).doubleValue(), 0);
			for (final String f : new String[] { "corrected.xml", "report.html", "matches.csv" })
				assertTrue(Files.exists(layer.resolve(f)), layer.resolve(f).toString());
			// the pool's matches are the layer's own rows (as its run found them), its ids made unique as "z/oid"
			if (z == 2) continue;
			final List<String> rows = Files.readAllLines(layer.resolve("matches.csv"));
			for (final String row : rows.subList(1, rows.size())) {
				final String[] f = row.split(",");
				expected.append(z).append('/').append(f[0]).append(',').append(f[1]).append(',').append(f[2]).append(',')
					.append(z).append('/').append(f[3]).append(',').append(f[4]).append(',').append(f[5]).append('\n');
			}
		}
		final StringBuilder got = new StringBuilder();
		final List<String> rows = Files.readAllLines(out.resolve("matches.csv"));
		for (final String row : rows.subList(1, rows.size())) {
			final String[] f = row.split(",");
			got.append(String.join(",", Arrays.copyOf(f, 6))).append('\n');
		}
		assertTrue(got.length() > 1000, "pooled matches");
		assertEquals(expected.toString(), got.toString(), "the pooled matches.csv: layers 0 and 1's rows");
		// one camera: the pooled K is the truth's within 4 standard errors, and better pinned than either layer's
		final double k = k(pooled), se = seK(pooled), truth = SynthPipeline.defaultK(TILE);
		assertEquals(truth, k, 4 * se, "pooled K");
		for (int z = 0; z < 2; z++)
			assertTrue(se < seK(json(out.resolve(AllLayersEstimate.layerFolder(z)).resolve("result.json"))), "se " + se);
		assertTrue(log.contains("pooled: one model over 3 layers, " + (rows.size() - 1 + matchesOf(2)) + " matches"),
			String.join("\n", log));
		assertTrue(result.verdictSummary().startsWith("verdict: "), result.verdictSummary());
	}

	private static int matchesOf(final int z) throws Exception {
		return Files.readAllLines(out.resolve(AllLayersEstimate.layerFolder(z)).resolve("matches.csv")).size() - 1;
	}

	@Test
	void renderTileSpecsRunLayerByZAndPoolTheSameMatches() throws Exception {
		// the first two layers as render's tile specs: one layer per z, tile ids the patches' oids
		final Path two = LayeredMontage.make(dir, "two.xml", TILE, new long[] { 21, 22 }, null);
		final Path specs = RenderMontage.write(two, dir.resolve("two.json"));
		final Path rout = dir.resolve("render");
		final AllLayersEstimate.Result r = new AllLayersEstimate(options(specs, rout), Progress.NONE).run();
		assertEquals(2, r.layers.size());
		for (int z = 0; z < 2; z++) {
			final Path layer = rout.resolve(AllLayersEstimate.layerFolder(z));
			assertTrue(Files.exists(layer.resolve("corrected_tiles.json")), "render specs give corrected_tiles.json");
			// each layer found what the project's layer found (render's patches are numbered anew: ids aside)
			assertEquals(withoutIds(out.resolve(AllLayersEstimate.layerFolder(z)).resolve("matches.csv")), withoutIds(layer
				.resolve("matches.csv")), "layer " + z);
		}
		// and the pool over them is the project's pool (which left its third layer out)
		assertEquals(withoutIds(out.resolve("matches.csv")), withoutIds(rout.resolve("matches.csv")));
		assertTrue(Files.readAllLines(rout.resolve("matches.csv")).get(1).startsWith("0/"), "ids z/oid");
		assertEquals(k(json(out.resolve("result.json"))), k(json(rout.resolve("result.json"))), 0);
	}

	@Test
	void optionConflictsAreRefusedBeforeTheFolderIsTouched() {
		final Path none = dir.resolve("never");
		final EstimateOptions layer = options(project, none);
		layer.layer = 1.0;
		final EstimateOptions tiles = options(project, none);
		tiles.tiles = new int[] { 0, 1 };
		final EstimateOptions sweep = options(project, none);
		sweep.sweepDx = SweepRange.parse("--sweep-dx", "-2:2:1");
		sweep.sweepDy = SweepRange.parse("--sweep-dy", "-2:2:1");
		for (final EstimateOptions o : new EstimateOptions[] { layer, tiles, sweep }) {
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> new AllLayersEstimate(o,
				Progress.NONE).run());
			assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind(), e.getMessage());
			assertTrue(e.getMessage().startsWith("--all-layers "), e.getMessage());
		}
		assertFalse(Files.exists(none), "no output folder");
	}

	@Test
	void aMissingImageInOneLayerIsOneLineNamingIt() throws Exception {
		// layer 1's first patch points at an image that is not there
		final String xml = text(project);
		final int layer1 = xml.indexOf("z=\"1.0\"");
		final int at = xml.indexOf("file_path=\"", layer1) + "file_path=\"".length();
		final Path broken = dir.resolve("broken.xml");
		Files.write(broken, (xml.substring(0, at) + "gone/" + xml.substring(at)).getBytes(StandardCharsets.UTF_8));
		final Path bout = dir.resolve("broken-out");
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> new AllLayersEstimate(options(
			broken, bout), Progress.NONE).run());
		assertEquals(OverlapLensException.Kind.BAD_INPUT, e.kind());
		assertTrue(e.getMessage().contains("gone/") && !e.getMessage().contains("\n"), e.getMessage());
		assertTrue(Files.exists(bout.resolve("error.txt")), "error.txt says why");
		assertFalse(Files.exists(bout.resolve("result.json")), "no pooled result.json");
	}

	@SuppressWarnings("unchecked")
	static Map<String, Object> json(final Path file) {
		return (Map<String, Object>) Json.read(file);
	}

	@SuppressWarnings("unchecked")
	static double k(final Map<String, Object> r) {
		return ((Number) ((Map<String, Object>) r.get("model")).get("K")).doubleValue();
	}

	@SuppressWarnings("unchecked")
	static double seK(final Map<String, Object> r) {
		return ((Number) ((Map<String, Object>) ((Map<String, Object>) r.get("model")).get("standard_error")).get("K"))
			.doubleValue();
	}

	/** matches.csv without its two tile id columns. */
	static String withoutIds(final Path matches) throws Exception {
		final StringBuilder b = new StringBuilder();
		for (final String row : Files.readAllLines(matches)) {
			final String[] f = row.split(",");
			f[0] = f[3] = "";
			b.append(String.join(",", f)).append('\n');
		}
		return b.toString();
	}

	static String text(final Path p) throws Exception {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}
}
