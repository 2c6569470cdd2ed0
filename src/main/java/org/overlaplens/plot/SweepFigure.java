package org.overlaplens.plot;

import java.awt.image.BufferedImage;
import java.util.List;

import org.overlaplens.fit.OffsetSweep;

/** The offset sweep as 4 heatmap panels (K, xc, yc, D), the best cell (lowest objective) marked. */
public final class SweepFigure {

	private SweepFigure() {}

	public static BufferedImage draw(final String title, final List<OffsetSweep.Row> rows, final double[] dxs,
		final double[] dys)
	{
		final double[][][] v = new double[4][dys.length][dxs.length];
		final OffsetSweep.Row best = OffsetSweep.best(rows);
		int[] mark = null;
		int i = 0;
		for (int iy = 0; iy < dys.length; iy++) for (int ix = 0; ix < dxs.length; ix++) {
			final OffsetSweep.Row r = rows.get(i++);
			v[0][iy][ix] = r.k;
			v[1][iy][ix] = r.xc;
			v[2][iy][ix] = r.yc;
			v[3][iy][ix] = r.d;
			if (r == best) mark = new int[] { ix, iy };
		}
		return HeatmapFigure.draw(title, new String[] { "K (px^-2)", "xc (px)", "yc (px)", "D (px, eq. 3)" }, v, dxs,
			dys, mark);
	}
}
