package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.MeanDistanceObjective;
import org.overlaplens.util.Json;
import org.overlaplens.trakem2.NonLinearTransformFit;
import org.overlaplens.io.AnalysisCsv;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.io.NonLinearTransformJson;
import org.overlaplens.io.RenderTransformJson;
import org.overlaplens.io.ResultJson;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.plot.Png;
import org.overlaplens.plot.SweepFigure;

/**
 * The {@code fit} command: correspondences measured by any tool (matches.csv), one tile size, tiles
 * identified by id. The fixed tile is the first one seen; initial offsets come from the median
 * displacement per pair, chained over a maximum spanning tree (by match count) from the fixed tile.
 * Writes DIR/result.json, DIR/render_transform.json and, with a sweep, DIR/sweep.csv and DIR/sweep.png.
 */
public final class FitPipeline {

	private FitPipeline() {}

	/** What fit takes: every option of the command, declared in {@link FitPipelineOptionSpecs}. */
	public static final class Options {
		public Path matches, out;
		/** Width and height of every tile, px (--tile-size, required). */
		public int width, height;
		public FitOptions fit = new FitOptions();
		/** The offset sweep; one axis alone sweeps only that one. */
		public SweepRange sweepDx, sweepDy;

		/** Refuses what no fit may take, in one line naming the option, before any work. */
		public void validate() {
			if (matches == null) throw OverlapLensException.badOption("fit needs MATCHES.csv");
			if (out == null) throw OverlapLensException.badOption("--out is required");
			FitPipelineOptionSpecs.SET.check(this);
			FitPipelineOptionSpecs.checkTileSize(width, height);
			fit.validate();
			if (sweepDx != null || sweepDy != null) EstimateOptions.checkSweep(sweepX(), sweepY());
		}

		SweepRange sweepX() {
			return sweepDx == null ? SweepRange.parse("--sweep-dx", "0:0:1") : sweepDx;
		}

		SweepRange sweepY() {
			return sweepDy == null ? SweepRange.parse("--sweep-dy", "0:0:1") : sweepDy;
		}
	}

	/** Runs fit; {@code progress} can stop it (a stopped run writes nothing), as estimate's can. */
	public static LensFit run(final Options o, final Progress progress) {
		// bad options before any work, so nothing is written for them
		o.validate();
		return org.overlaplens.util.Cancellation.during(progress::cancelled, () -> fit(o));
	}

	private static LensFit fit(final Options o) {
		final Path matchesCsv = o.matches, outDir = o.out;
		final int width = o.width, height = o.height;
		final FitOptions options = o.fit;
		double[] dxs = null, dys = null;
		if (o.sweepDx != null || o.sweepDy != null) {
			dxs = o.sweepX().values();
			dys = o.sweepY().values();
		}
		// replaces only what an earlier fit wrote there and nobody changed since
		final OutputFolder folder = OutputFolder.open(outDir, "fit", java.util.Arrays.asList(OUTPUT_NAMES));
		try {
			folder.refuseInput(matchesCsv, "input MATCHES.csv");
			final List<PointMatch> matches = MatchesCsv.read(matchesCsv);
			if (matches.isEmpty()) throw OverlapLensException.inFile(matchesCsv, "no matches");
			checkInside(matches, width, height, matchesCsv);
			final String fixed = matches.get(0).tileA;
			final TileSet tiles;
			final LensFit fit;
			try {
				final Map<String, double[]> offsets = initialOffsets(matches, fixed);
				if (options.folds > matches.size()) throw OverlapLensException.badOption("--folds " + options.folds +
					" is more than the " + matches.size() + " matches of " + matchesCsv + "; use fewer folds");
				final Map<String, int[]> sizes = new LinkedHashMap<>();
				for (final String id : offsets.keySet()) sizes.put(id, new int[] { width, height });
				tiles = new TileSet(sizes, offsets, fixed);
				fit = tiles.fit(matches, options);
			}
			catch (final OverlapLensException e) {
				// what the data cannot support is a problem of the file: say which
				if (e.kind() == OverlapLensException.Kind.BAD_OPTION) throw e;
				throw OverlapLensException.inFile(e.kind(), matchesCsv, e.getMessage());
			}
			// the same TrakEM2 transform estimate writes, so apply and the Groovy script can use this result
			final NonLinearTransformFit.Result nlt = NonLinearTransformFit.fit(AffineFreeCorrection.of(fit.model, width,
				height), width, height, options.degree);
			List<OffsetSweep.Row> rows = null;
			if (dxs != null) {
				final MeanDistanceObjective base = tiles.sweepObjective(matches, options);
				rows = OffsetSweep.run(base, 1, dxs, dys);
				// as estimate: a best cell that ran off is never reported without saying so (console and result.json)
				final String ranOff = OffsetSweep.ranOffWarning(rows, width, height);
				if (ranOff != null) fit.warnings.add(ranOff);
			}
			final String result = Json.write(ResultJson.build(fit, NonLinearTransformJson.of(nlt)));
			// everything computed: only now is the folder made; the earlier outputs go once the new ones are in place
			folder.removeEarlierOutputs();
			try {
				if (rows != null) {
					folder.write("sweep.csv", AnalysisCsv.sweep(rows));
					folder.writeBytes("sweep.png", Png.encode(SweepFigure.draw("Offset sweep of tile '" +
						fit.tiles.get(1) + "', regularizer " + options.regularizer, rows, dxs, dys, width, height)));
				}
				folder.write("render_transform.json", RenderTransformJson.encode(nlt));
				folder.writeString("result.json", result);
				folder.record();
			}
			catch (final RuntimeException | Error e) {
				// the earlier outputs stay as they were
				folder.failed("fit failed");
				throw e;
			}
			return fit;
		}
		finally {
			folder.close();
		}
	}

	/** How far outside its tile (a fraction of the side) a match's point may lie before the file is refused. */
	static final double FAR_OUTSIDE = 0.1;

	/** Files fit writes into its folder. */
	static final String[] OUTPUT_NAMES = { "result.json", "sweep.csv", "sweep.png", "render_transform.json" };

	/**
	 * Refuses data where more than 5% of the points lie outside the tile, or any lies far outside it (more than
	 * {@link #FAR_OUTSIDE} of the tile's side): no feature of a tile is found there, whatever went wrong.
	 */
	static void checkInside(final List<PointMatch> matches, final int w, final int h, final Path file) {
		int bad = 0;
		PointMatch first = null;
		final double fx = FAR_OUTSIDE * w, fy = FAR_OUTSIDE * h;
		for (final PointMatch m : matches) {
			if (m.xa < -fx || m.ya < -fy || m.xa > w + fx || m.ya > h + fy || m.xb < -fx || m.yb < -fy || m.xb > w + fx ||
				m.yb > h + fy) throw OverlapLensException.inFile(file, "match " + m + " lies far outside the " + w + "x" +
					h + " tile (more than " + Math.round(100 * FAR_OUTSIDE) + "% of its side); is --tile-size right?");
		}
		for (final PointMatch m : matches) {
			if (m.xa < -1 || m.ya < -1 || m.xa > w + 1 || m.ya > h + 1 || m.xb < -1 || m.yb < -1 || m.xb > w + 1 ||
				m.yb > h + 1)
			{
				if (first == null) first = m;
				bad++;
			}
		}
		// a few wild matches may fall outside (outliers); many mean the tile size is wrong
		if (bad > 0.05 * matches.size()) throw OverlapLensException.inFile(file, bad + " of " + matches.size() +
			" matches lie outside the " + w + "x" + h +
			" tile (first: " + first + "); is --tile-size right?");
	}

	/**
	 * Offsets (montage position of each tile's origin) from the median displacement per pair: a point at
	 * a in A and b in B means offset_B = offset_A + (a - b). Chained over the maximum spanning tree by
	 * match count from the fixed tile (offset 0, 0); pairs with fewer than 3 matches are not used.
	 */
	public static Map<String, double[]> initialOffsets(final List<PointMatch> matches, final String fixed) {
		final Map<String, Map<String, List<double[]>>> pairs = new LinkedHashMap<>();
		final List<String> tiles = new ArrayList<>();
		for (final PointMatch m : matches) {
			if (!tiles.contains(m.tileA)) tiles.add(m.tileA);
			if (!tiles.contains(m.tileB)) tiles.add(m.tileB);
			pairs.computeIfAbsent(m.tileA, k -> new LinkedHashMap<>()).computeIfAbsent(m.tileB, k -> new ArrayList<>())
				.add(new double[] { m.xa - m.xb, m.ya - m.yb });
			pairs.computeIfAbsent(m.tileB, k -> new LinkedHashMap<>()).computeIfAbsent(m.tileA, k -> new ArrayList<>())
				.add(new double[] { m.xb - m.xa, m.yb - m.ya });
		}
		final Map<String, double[]> off = new LinkedHashMap<>();
		off.put(fixed, new double[] { 0, 0 });
		while (off.size() < tiles.size()) {
			String from = null, to = null;
			int best = 2;
			for (final String a : off.keySet()) for (final Map.Entry<String, List<double[]>> e : pairs.get(a).entrySet())
				if (!off.containsKey(e.getKey()) && e.getValue().size() > best) {
					best = e.getValue().size();
					from = a;
					to = e.getKey();
				}
			if (to == null) {
				for (final String t : tiles) if (!off.containsKey(t)) {
					int n = 0;
					String partner = null;
					for (final Map.Entry<String, List<double[]>> e : pairs.get(t).entrySet())
						if (e.getValue().size() > n) {
							n = e.getValue().size();
							partner = e.getKey();
						}
					throw new OverlapLensException("too few matches to place tile '" + t + "': its best pair ('" + t +
						"', '" + partner + "') has " + n + ", at least 3 needed with a tile connected to '" + fixed + "'");
				}
			}
			final List<double[]> d = pairs.get(from).get(to);
			final double[] xs = new double[d.size()], ys = new double[d.size()];
			for (int i = 0; i < xs.length; i++) {
				xs[i] = d.get(i)[0];
				ys[i] = d.get(i)[1];
			}
			final double[] o = off.get(from);
			off.put(to, new double[] { o[0] + median(xs), o[1] + median(ys) });
		}
		return off;
	}

	static double median(final double[] v) {
		final double[] s = v.clone();
		java.util.Arrays.sort(s);
		final int n = s.length;
		return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
	}
}
