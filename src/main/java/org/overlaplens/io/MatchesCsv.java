package org.overlaplens.io;

import org.overlaplens.match.PointMatch;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.MatchResiduals;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.CsvWriter;
import org.overlaplens.util.Encoder;

/**
 * matches.csv of docs/cli.md: header {@code tile_a,x_a,y_a,tile_b,x_b,y_b}, one row per pairwise
 * correspondence, raw pixel coordinates; estimate appends {@code residual_px,inlier} (after the fit: the
 * match's raw-pixel residual, and {@code true}/{@code false} for whether the fit kept it). Also the input of
 * {@code fit}, so reading is strict: the six columns first, further columns (ours or anyone's) allowed and
 * ignored, every row as many fields as the header; any malformed row is refused with its line number.
 */
public final class MatchesCsv {

	public static final String HEADER = "tile_a,x_a,y_a,tile_b,x_b,y_b";
	/** The columns estimate appends after the fit. */
	public static final String FIT_COLUMNS = "residual_px,inlier";

	private MatchesCsv() {}

	/** The six columns only (correspondences without a fit, e.g. for {@code fit}). */
	public static Encoder encode(final List<PointMatch> matches) {
		return CsvWriter.encode(HEADER, csv -> {
			for (final PointMatch m : matches)
				csv.add(m.tileA).add(m.xa).add(m.ya).add(m.tileB).add(m.xb).add(m.yb).endRow();
		});
	}

	/** With each match's residual in px after the fit (NaN if the fit did not see it) and its inlier flag. */
	public static Encoder encode(final List<PointMatch> matches, final MatchResiduals fit) {
		return CsvWriter.encode(HEADER + "," + FIT_COLUMNS, csv -> {
			for (final PointMatch m : matches)
				csv.add(m.tileA).add(m.xa).add(m.ya).add(m.tileB).add(m.xb).add(m.yb).add(fit.residualPx(m)).add(fit
					.inlier(m)).endRow();
		});
	}

	public static List<PointMatch> read(final Path file) {
		final String text;
		try {
			text = new String(Files.readAllBytes(file), StandardCharsets.UTF_8);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		return parse(text, file);
	}

	public static List<PointMatch> parse(final String text, final Object file) {
		final List<PointMatch> out = new ArrayList<>();
		try (BufferedReader r = new BufferedReader(new StringReader(text))) {
			String line = r.readLine();
			if (line == null) throw OverlapLensException.inFile(file, "empty file, expected the header " + HEADER);
			if (line.startsWith("\ufeff")) line = line.substring(1);
			final int columns = columns(line, file);
			int n = 1;
			while ((line = r.readLine()) != null) {
				n++;
				if (line.trim().isEmpty()) continue;
				final String[] f = line.split(",", -1);
				if (f.length != columns)
					throw OverlapLensException.atLine(file, n, "expected " + columns + " comma-separated fields, found " +
						f.length);
				final String a = f[0].trim(), b = f[3].trim();
				if (a.isEmpty() || b.isEmpty()) throw OverlapLensException.atLine(file, n, "empty tile id");
				// a tile's overlap with itself says nothing of the lens (every residual is 0 after any model)
				if (a.equals(b)) throw OverlapLensException.atLine(file, n, "tile '" + abbreviate(a) +
					"' matched with itself (tile_a = tile_b); a match joins two tiles");
				out.add(new PointMatch(a, number(f[1], file, n), number(f[2], file, n), b, number(f[4], file, n),
					number(f[5], file, n)));
			}
		}
		catch (final IOException e) {
			throw new IllegalStateException(e); // reading a String cannot fail
		}
		return out;
	}

	/**
	 * The header's column count: {@link #HEADER} first (estimate's own files and any tool's), then any further
	 * columns (estimate's {@link #FIT_COLUMNS}, or another tool's), which reading ignores.
	 */
	private static int columns(final String header, final Object file) {
		final String h = header.trim().replace(" ", "");
		final String[] names = h.split(",", -1);
		final boolean ok = names.length >= 6 && String.join(",", Arrays.copyOf(names, 6)).equalsIgnoreCase(HEADER);
		if (!ok) throw OverlapLensException.atLine(file, 1, "expected the header " + HEADER + " (further columns " +
			"may follow), found '" + abbreviate(header) + "'");
		for (int i = 6; i < names.length; i++) if (names[i].isEmpty()) throw OverlapLensException.atLine(file, 1,
			"column " + (i + 1) + " of the header has no name");
		return names.length;
	}

	private static double number(final String s, final Object file, final int line) {
		final double v;
		try {
			v = Double.parseDouble(s.trim());
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.atLine(file, line, "'" + abbreviate(s) + "' is not a number");
		}
		if (!Double.isFinite(v)) throw OverlapLensException.atLine(file, line, "coordinate '" + abbreviate(s) +
			"' is not finite");
		return v;
	}

	private static String abbreviate(final String s) {
		final String t = s.replaceAll("\\p{Cntrl}", "?");
		return t.length() > 40 ? t.substring(0, 40) + "..." : t;
	}
}
