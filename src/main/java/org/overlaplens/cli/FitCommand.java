package org.overlaplens.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.Verdict;
import org.overlaplens.pipeline.FitPipeline;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "fit", mixinStandardHelpOptions = true,
	description = { "Fits a distortion model to correspondences measured by other tools (matches.csv).",
		"Outputs in DIR: result.json (with the verdict, also printed last), render_transform.json (the correction as a render transform spec), sweep.csv " +
			"and sweep.png (when swept)." })
public final class FitCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Parameters(index = "0", paramLabel = "MATCHES.csv", description = "Header tile_a,x_a,y_a,tile_b,x_b,y_b (further columns, e.g. estimate's residual_px,inlier, are " +
		"ignored); raw pixels.")
	Path matches;

	@Option(names = "--tile-size", required = true, paramLabel = "W,H", description = "Tile size in pixels.")
	String tileSize;

	@Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder (result.json). A rerun " +
		"replaces only files an earlier fit wrote there and nobody changed since.")
	Path out;

	@Mixin
	FitArguments fitArguments;

	@Option(names = "--sweep-dx", paramLabel = "FROM:TO:STEP", description = "Offset sweep of the second tile (sweep.csv, sweep.png).")
	String sweepDx;

	@Option(names = "--sweep-dy", paramLabel = "FROM:TO:STEP", description = "Offset sweep in y.")
	String sweepDy;

	/** {@code --tile-size W,H} (fit and plan), refused in one line unless it is two integers. */
	static int[] tileSize(final String text) {
		final String[] s = text.split(",");
		try {
			if (s.length != 2) throw new NumberFormatException();
			return new int[] { Integer.parseInt(s[0].trim()), Integer.parseInt(s[1].trim()) };
		}
		catch (final NumberFormatException e) {
			throw badTileSize(text);
		}
	}

	private static OverlapLensException badTileSize(final String text) {
		return OverlapLensException.badOption("--tile-size must be W,H in pixels, e.g. 2048,2048 (got '" + text + "')");
	}

	@Override
	public Integer call() {
		final int[] size = tileSize(tileSize);
		final int w = size[0], h = size[1];
		if (w < 1 || h < 1) throw badTileSize(tileSize);
		final FitOptions o = new FitOptions();
		fitArguments.into(o);
		// fit's polynomial may go higher than estimate's (whose degree is also the NonLinearTransform's, 1..9)
		if (o.degree < 2 || o.degree > 12) throw OverlapLensException.badOption("--degree must be 2 to 12");
		final LensFit fit = FitPipeline.run(matches, w, h, out, o, sweepDx, sweepDy);
		spec.commandLine().getOut().println(String.format(java.util.Locale.ROOT,
			"%s model: residual rms %.3f -> %.3f px (held-out %s), %d of %d matches inliers; %s", fit.model.type(),
			fit.before.rms, fit.after.rms, fit.heldout == null ? "n/a" : String.format(java.util.Locale.ROOT, "%.3f px",
				fit.heldout.rms), fit.inliers, fit.total, out.resolve("result.json")));
		for (final String warn : fit.warnings) spec.commandLine().getErr().println("warning: " + warn);
		spec.commandLine().getOut().println(org.overlaplens.fit.PriorVerdict.summary(fit));
		return 0;
	}
}
