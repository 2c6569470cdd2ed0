package org.overlaplens.plot;

import java.awt.image.BufferedImage;
import java.util.List;

import org.overlaplens.fit.OffsetSweep;

/**
 * The offset sweep as 4 heatmap panels (K, xc, yc, D): cells that ran off ({@link OffsetSweep#ranOff}) grey,
 * the best cell that did not (lowest objective) marked.
 */
public final class SweepFigure {

	private SweepFigure() {}

	/** Without the tile's size: no cell greyed, the lowest objective marked (benchmarks). */
	public static BufferedImage draw(final String title, final List<OffsetSweep.Row> rows, final double[] dxs,
		final double[] dys)
	{
		return draw(title, rows, dxs, dys, 0, 0);
	}

	/** width, height: the tile's size (px), against which a cell's centre runs off (0: nothing runs off). */
	public static BufferedImage draw(final String title, final List<OffsetSweep.Row> rows, final double[] dxs,
		final double[] dys, final int width, final int height)
	{
		final double[][][] v = new double[4][dys.length][dxs.length];
		final boolean[][] off = new boolean[dys.length][dxs.length];
		boolean any = false;
		final boolean sized = width > 0 && height > 0;
		final OffsetSweep.Row best = sized ? OffsetSweep.bestSettled(rows, width, height) : OffsetSweep.best(rows);
		int[] mark = null;
		int i = 0;
		for (int iy = 0; iy < dys.length; iy++) for (int ix = 0; ix < dxs.length; ix++) {
			final OffsetSweep.Row r = rows.get(i++);
			v[0][iy][ix] = r.k;
			v[1][iy][ix] = r.xc;
			v[2][iy][ix] = r.yc;
			v[3][iy][ix] = r.d;
			off[iy][ix] = sized && OffsetSweep.ranOff(r, width, height);
			any |= off[iy][ix];
			if (r == best) mark = new int[] { ix, iy };
		}
		return HeatmapFigure.draw(title, new String[] { "K (px^-2)", "xc (px)", "yc (px)", "D (px, eq. 3)" }, v, dxs,
			dys, mark, any ? off : null);
	}
}
