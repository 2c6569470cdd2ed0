package org.overlaplens.report;

import java.util.List;
import java.util.Map;

import org.overlaplens.analysis.BandRegression;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.Regularizer;
import org.overlaplens.match.Overlap;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;

/**
 * What an estimate run hands its report page and figures: the algorithm packages' results and plain values
 * (the pipeline fills it; the report knows no pipeline type). One layer: its patches in the order the fit and
 * result.json's "input" list them, each with its one name ("title (oid N)", the pipeline's TileName).
 */
public final class EstimateRun {

	public final TrakEM2Project project;
	public final List<TrakEM2Patch> patches;
	/** Each patch's name, in the patches' order. */
	public final List<String> tileNames;
	public final LensFit fit;
	/** result.json as written (verdict, warnings, input, corrected_project, software). */
	public final Map<String, Object> result;
	public final Analyses analyses;
	/** The method's offset sweep; null when none ran. */
	public final Sweep sweep;
	public final Settings settings;
	public final Written written;

	public EstimateRun(final TrakEM2Project project, final List<TrakEM2Patch> patches, final List<String> tileNames,
		final LensFit fit, final Map<String, Object> result, final Analyses analyses, final Sweep sweep,
		final Settings settings, final Written written)
	{
		this.project = project;
		this.patches = patches;
		this.tileNames = tileNames;
		this.fit = fit;
		this.result = result;
		this.analyses = analyses;
		this.sweep = sweep;
		this.settings = settings;
		this.written = written;
	}

	/** The name of the patch with this oid, or the oid itself when it is none of the layer's. */
	String nameOf(final String oid) {
		for (int i = 0; i < patches.size(); i++) if (patches.get(i).oid.equals(oid)) return tileNames.get(i);
		return oid;
	}

	/** The method's analyses on one 4-way overlap (Figure 1, Table 2); null lists when none ran. */
	public static final class Analyses {
		/** The analysed 4-way region; null when none. */
		public final Overlap region;
		public final List<PatchStatistics.Patch> patches;
		public final List<BandRegression.Band> bands;
		/** Which block was analysed and why that one, or why none was. */
		public final String note;

		public Analyses(final Overlap region, final List<PatchStatistics.Patch> patches,
			final List<BandRegression.Band> bands, final String note)
		{
			this.region = region;
			this.patches = patches;
			this.bands = bands;
			this.note = note;
		}

		/** No analysis ran. */
		public static Analyses none(final String note) {
			return new Analyses(null, null, null, note);
		}
	}

	/** The method's offset sweep (Figures 2-5): the moved tile, the shifts tried and one row per cell. */
	public static final class Sweep {
		public final String movedTile;
		public final double[] dxs, dys;
		public final List<OffsetSweep.Row> rows;

		public Sweep(final String movedTile, final double[] dxs, final double[] dys, final List<OffsetSweep.Row> rows) {
			this.movedTile = movedTile;
			this.dxs = dxs;
			this.dys = dys;
			this.rows = rows;
		}
	}

	/** The options the page and figures quote: values as the run used them, every option as result.json has it. */
	public static final class Settings {
		/** --analysis-window and --norm (the method's w and t of the 4-way analysis). */
		public final double analysisWindow, norm;
		/** --degree of corrected.xml's NonLinearTransform. */
		public final int degree;
		public final Regularizer regularizer;
		public final double lambda;
		/** Every option (result.json's "options"). */
		public final Map<String, Object> options;
		/** The page's "Reproduce" section: how to run it again, and the line to run. */
		public final String reproduceHow, reproduceLine;

		public Settings(final double analysisWindow, final double norm, final int degree, final Regularizer regularizer,
			final double lambda, final Map<String, Object> options, final String reproduceHow, final String reproduceLine)
		{
			this.analysisWindow = analysisWindow;
			this.norm = norm;
			this.degree = degree;
			this.regularizer = regularizer;
			this.lambda = lambda;
			this.options = options;
			this.reproduceHow = reproduceHow;
			this.reproduceLine = reproduceLine;
		}
	}

	/** What corrected.xml got: the NonLinearTransform's fit error and how many patches it went into. */
	public static final class Written {
		public final double maxFitErrorPx;
		public final int corrected, skipped;

		public Written(final double maxFitErrorPx, final int corrected, final int skipped) {
			this.maxFitErrorPx = maxFitErrorPx;
			this.corrected = corrected;
			this.skipped = skipped;
		}
	}
}
