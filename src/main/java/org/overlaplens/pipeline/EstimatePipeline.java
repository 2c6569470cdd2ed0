package org.overlaplens.pipeline;

import org.overlaplens.OverlapLensException;

/** The whole estimate job: read, features, matching, analyses, fit, corrected project, report. */
public final class EstimatePipeline {

	private final EstimateOptions options;
	private final Progress progress;

	public EstimatePipeline(final EstimateOptions options, final Progress progress) {
		this.options = options;
		this.progress = progress;
	}

	public EstimateResult run() {
		throw new OverlapLensException("'estimate' is not yet available in this build");
	}
}
