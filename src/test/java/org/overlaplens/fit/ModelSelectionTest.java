package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.io.ResultJson;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;

class ModelSelectionTest {

	static final int W = 768;

	static LensFit auto(final SyntheticMatches s, final List<PointMatch> m, final FitOptions o) {
		return LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 2), s.ids.get(0), o);
	}

	static FitOptions autoOptions() {
		final FitOptions o = FitOptions.reportMethod();
		o.model = ModelChoice.AUTO;
		o.folds = 0;
		return o;
	}

	@Test
	void aDivisionTruthPicksDivisionByParsimonyAndRecordsEveryCandidate() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.25);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 1.5e-8, 400, 370);
		final List<PointMatch> m = s.matches(truth, 400, 0.3, 0.02, 41);
		final LensFit f = auto(s, m, autoOptions());
		assertEquals("division", f.model.type(), f.modelChoice.model.reason);
		final ModelChoiceRecord.Stage st = f.modelChoice.model;
		final List<String> labels = new ArrayList<>();
		for (final ModelChoiceRecord.Entry e : st.candidates) labels.add(e.label());
		assertEquals(java.util.Arrays.asList("division", "division2", "brown", "polynomial d=2", "polynomial d=3",
			"polynomial d=4", "polynomial d=5"), labels, "the polynomial's degree is chosen too");
		assertEquals("division", st.chosen().label());
		assertTrue(st.chosen().withinNoise);
		// the more flexible families fit these matches as well: they are within noise, division is simplest
		double best = Double.POSITIVE_INFINITY;
		for (final ModelChoiceRecord.Entry e : st.candidates) if (e.refused == null) best = Math.min(best, e.cvRmsPx);
		assertTrue(st.chosen().cvRmsPx < 1.05 * best, st.chosen().cvRmsPx + " vs " + best);
		assertTrue(st.reason.startsWith("division "), st.reason);
		assertEquals(8, f.modelChoice.folds, "3 x 3 blocks, the middle one outside 25% strips");
		assertEquals(1.5e-8, f.modelValues[0], 0.05 * 1.5e-8, "K");
		// result.json
		final Map<String, Object> root = ResultJson.build(f, null);
		@SuppressWarnings("unchecked")
		final Map<String, Object> mc = (Map<String, Object>) root.get("model_choice");
		assertNotNull(mc);
		assertEquals(7, ((List<?>) mc.get("candidates")).size());
		assertEquals("division", ((Map<?, ?>) mc.get("chosen")).get("model"));
		assertFalse(mc.containsKey("tile_model_candidates"), "the placement was not asked to be chosen");
		int chosen = 0;
		for (final Object c : (List<?>) root.get("candidates")) if (Boolean.TRUE.equals(((Map<?, ?>) c).get("chosen")))
			chosen++;
		assertEquals(1, chosen, "exactly one candidate is the fit");
	}

	/** The polynomial-3 of LensEstimatorTest at W: 1 to 2 px at the tile's edge, not radial. */
	static PolynomialModel cubicTruth() {
		return LensEstimatorTest.nonRadialTruth(W);
	}

	@Test
	void aCubicTruthSeenOnlyInTenPercentStripsDoesNotPickDegreeFive() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.1);
		final PolynomialModel truth = cubicTruth();
		final List<PointMatch> m = s.matches(truth, 1000, 0.3, 0.02, 43);
		final LensFit f = auto(s, m, autoOptions());
		final ModelChoiceRecord.Entry c = f.modelChoice.model.chosen();
		assertFalse(c.model.equals("polynomial") && c.degree == 5, "chose " + c.label() + ": " + f.modelChoice.model
			.reason);
		// and what it chose is nearer the truth over the whole tile than no correction
		final double none = CorrectionUncertainty.affineFreeSize(truth)[0];
		final double err = CorrectionUncertainty.affineFreeRms(f.model, truth);
		assertTrue(err < none, c.label() + ": field error " + err + " px against " + none + " px uncorrected");
	}

	@Test
	void tileModelAutoKeepsTranslationsForTilesThatAreTranslated() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.25);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 1.5e-8, 400, 370);
		final List<PointMatch> m = s.matches(truth, 400, 0.3, 0.02, 45);
		final FitOptions o = FitOptions.reportMethod();
		o.parseChoices("division", "reprojection", "none", "auto");
		o.folds = 0;
		final LensFit f = auto(s, m, o);
		assertEquals(TilePlacement.TRANSLATION, f.tileModel, f.modelChoice.placement.reason);
		assertEquals(4, f.modelChoice.placement.candidates.size());
		assertEquals(null, f.modelChoice.model, "--model division: only the placement was chosen");
		final Map<String, Object> mc = ResultJson.build(f, null);
		assertEquals("translation", ((Map<?, ?>) ((Map<?, ?>) mc.get("model_choice")).get("chosen")).get("tile_model"));
	}

	/**
	 * Many tiles (9 x 9 > RepresentativeTiles.MAX_TILES): the choice runs on 45 representative tiles, the chosen
	 * model is then fitted to all 81, and model_choice.tiles says so.
	 */
	@Test
	void manyTilesAreChosenOnARepresentativeSetAndFittedOnAll() {
		final int w = 256;
		final SyntheticMatches s = RepresentativeTilesTest.grid(9, 9, 0);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 1.2e-6, 0.52 * w, 0.47 * w);
		final List<PointMatch> m = s.matches(truth, 3000, 0.2, 0.01, 17);
		final FitOptions o = autoOptions();
		o.degree = 3;
		final LensFit f = auto(s, m, o);
		assertEquals(81, f.tiles.size(), "the final fit places every tile");
		assertEquals(81, f.offsets.size());
		assertEquals("division", f.model.type(), f.modelChoice.model.reason);
		assertEquals(truth.parameters()[0], f.model.parameters()[0], 0.05 * truth.parameters()[0], "K");
		@SuppressWarnings("unchecked")
		final Map<String, Object> mc = (Map<String, Object>) ResultJson.build(f, null).get("model_choice");
		@SuppressWarnings("unchecked")
		final Map<String, Object> tiles = (Map<String, Object>) mc.get("tiles");
		assertNotNull(tiles, "model_choice.tiles");
		assertEquals("representative tiles", tiles.get("chosen_on"));
		assertEquals(45, tiles.get("tiles"));
		assertEquals(81, tiles.get("of"));
		// the same fit as naming the choice
		final FitOptions named = new FitOptions();
		named.folds = 0;
		final LensFit direct = auto(s, m, named);
		assertEquals(direct.model.parameters()[0], f.model.parameters()[0], 0, "K as --model division gives it");
		// few tiles: no key
		final SyntheticMatches small = SyntheticMatches.grid(W, 3, 3, 0.25);
		final LensFit g = auto(small, small.matches(RadialDivisionModel.division(W, W, 1.5e-8, 400, 370), 400, 0.3,
			0.02, 41), autoOptions());
		assertFalse(((Map<?, ?>) ResultJson.build(g, null).get("model_choice")).containsKey("tiles"));
	}

	@Test
	void theChoiceIsTheSameBitsOnOneThreadAndOnSeveral() {
		// the candidates and the folds are fitted side by side on the threads: nothing may depend on that
		final SyntheticMatches s = SyntheticMatches.grid(W, 2, 2, 0.2);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 1.5e-8, 400, 370);
		final List<PointMatch> m = s.matches(truth, 400, 0.3, 0.02, 7);
		final String[] json = new String[2];
		for (int k = 0; k < 2; k++) {
			final FitOptions o = autoOptions();
			o.tileModelAuto = true;
			o.threads = k == 0 ? 1 : 3;
			json[k] = String.valueOf(ResultJson.build(auto(s, m, o), null));
		}
		assertTrue(json[0].contains("model_choice"), json[0]);
		assertEquals(json[0], json[1]);
	}
}
