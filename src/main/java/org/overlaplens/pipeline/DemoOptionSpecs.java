package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;

import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/** Every option of {@code demo} ({@link DemoPipeline.Options}), declared once: the command line is made from {@link #SET}. */
public final class DemoOptionSpecs {

	private DemoOptionSpecs() {}

	public static final OptionSpec<DemoPipeline.Options> OUT = OptionSpec.<DemoPipeline.Options> of("--out", Kind.TEXT,
		o -> o.out, (o, v) -> o.out = Paths.get(v.toString())).label("DIR").group(EstimateOptionSpecs.INPUT).help(
			"Output folder.");

	public static final OptionSpec<DemoPipeline.Options> THREADS = EstimateOptionSpecs.<DemoPipeline.Options> threads(
		o -> o.threads, (o, n) -> o.threads = n, "Threads of synth and estimate", "Threads of synth and estimate; the " +
			"result does not depend on it.").range(1, false, EstimateOptions.MAX_THREADS);

	public static final OptionSet<DemoPipeline.Options> SET = OptionSet.of(DemoPipeline.Options::new, Arrays.asList(OUT,
		THREADS));
}
