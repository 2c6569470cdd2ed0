package org.overlaplens.pipeline;

import java.util.Map;

import org.overlaplens.report.EstimateRun;
import org.overlaplens.trakem2.TrakEM2Project;

/**
 * One layer's estimate as report/ takes it ({@link EstimateRun}): the pipeline's records turned into the
 * algorithm packages' types and plain values, so that the page and the figures know no pipeline type.
 */
final class LayerReport {

	private LayerReport() {}

	static EstimateRun of(final EstimateOptions o, final TrakEM2Project project, final LayerEstimate layer,
		final Map<String, Object> result, final ApplyPipeline.Summary applied)
	{
		final Reproduce again = Reproduce.of(o.commandLine);
		final EstimateRun.Settings settings = new EstimateRun.Settings(o.analysisWindow, o.norm, o.fit.degree,
			o.fit.regularizer, o.fit.lambda, o.toMap(), again.how, again.line);
		final EstimateRun.Written written = new EstimateRun.Written(applied.fit.maxErrorPx, applied.corrected.size(),
			applied.skipped.size());
		return new EstimateRun(project, layer.patches, TileName.all(layer.patches), layer.fit, result, analyses(
			layer.analysis), sweep(layer.sweep), settings, written);
	}

	static EstimateRun.Analyses analyses(final FourWayOverlapAnalysis a) {
		return new EstimateRun.Analyses(a.region, a.patches, a.bands, a.note);
	}

	static EstimateRun.Sweep sweep(final LayerEstimate.Sweep s) {
		return s == null ? null : new EstimateRun.Sweep(s.movedTile, s.dxs, s.dys, s.rows);
	}
}
