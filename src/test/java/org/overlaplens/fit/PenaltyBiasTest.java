package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class PenaltyBiasTest {

	/**
	 * Diagonal A and P: per direction the penalised fit is s theta with s = a / (a + p), its bias -(1 - s) theta,
	 * and the truncated series at the fitted s theta finds 1 - (1 - s)^TERMS of it.
	 */
	@Test
	void theSeriesFindsItsShareOfTheBiasInEachDirection() {
		final double[] a = { 4, 1, 1, 0.25, 0 }, pen = { 0, 1, 3, 1, 2 }, truth = { 1, -2, 0.5, 3, 1 };
		final int nm = a.length, p = nm + 2; // two placement parameters, unpenalised, after the model
		final double[][] inverse = new double[p][p], penalty = new double[nm][nm];
		final double[] fitted = new double[p];
		for (int i = 0; i < p; i++) {
			final double ai = i < nm ? a[i] : 1, pi = i < nm ? pen[i] : 0;
			inverse[i][i] = 1 / (ai + pi);
			if (i < nm) {
				penalty[i][i] = pi;
				fitted[i] = ai / (ai + pi) * truth[i];
			}
			else fitted[i] = 7; // placements: never read
		}
		final PenaltyBias b = PenaltyBias.at(inverse, penalty, fitted);
		for (int i = 0; i < nm; i++) {
			final double s = a[i] / (a[i] + pen[i]), trueBias = -(1 - s) * truth[i];
			// s = 0 (the data see nothing): nothing to scale back from, no bias found
			final double share = s == 0 ? 0 : 1 - Math.pow(1 - s, PenaltyBias.TERMS);
			assertEquals(share * trueBias, b.bias[i], 1e-12, "direction " + i);
		}
		assertEquals(0, b.bias[0], 0, "an unpenalised direction has no bias");
	}
}
