package org.overlaplens.io;

import org.overlaplens.sift.Feature;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.CsvWriter;
import org.overlaplens.util.Encoder;

/**
 * features.csv: header {@code x,y,scale,orientation,d0,..,d127}, one feature per row, coordinates in the
 * image's pixels (pixel centres at integers), descriptor bytes as unsigned integers.
 */
public final class FeaturesCsv {

	private FeaturesCsv() {}

	public static String header(final int descriptorLength) {
		final StringBuilder sb = new StringBuilder("x,y,scale,orientation");
		for (int i = 0; i < descriptorLength; i++)
			sb.append(",d").append(i);
		return sb.toString();
	}

	public static Encoder encode(final List<Feature> features) {
		final int len = features.isEmpty() ? 128 : features.get(0).descriptor.length;
		return CsvWriter.encode(header(len), csv -> {
			for (final Feature f : features) {
				csv.add(f.x).add(f.y).add(f.scale).add(f.orientation);
				for (final byte b : f.descriptor)
					csv.add(b & 0xff);
				csv.endRow();
			}
		});
	}

	public static List<Feature> read(final Path file) {
		final List<Feature> out = new ArrayList<>();
		try (BufferedReader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
			String line = r.readLine();
			if (line == null) throw OverlapLensException.inFile(file, "empty file, expected the header x,y,scale,...");
			if (line.startsWith("\ufeff")) line = line.substring(1);
			final String[] head = line.split(",", -1);
			final int len = head.length - 4;
			if (len < 1 || !line.trim().equals(header(len)))
				throw OverlapLensException.atLine(file, 1, "expected the header x,y,scale,orientation,d0,..,dN");
			int n = 1;
			while ((line = r.readLine()) != null) {
				n++;
				if (line.trim().isEmpty()) continue;
				final String[] f = line.split(",", -1);
				if (f.length != head.length)
					throw OverlapLensException.atLine(file, n, "expected " + head.length + " fields, found " + f.length);
				try {
					final byte[] d = new byte[len];
					for (int i = 0; i < len; i++) {
						final int v = Integer.parseInt(f[4 + i].trim());
						if (v < 0 || v > 255) throw OverlapLensException.atLine(file, n, "descriptor value " + v +
							" is outside 0..255");
						d[i] = (byte) v;
					}
					final double x = Double.parseDouble(f[0]), y = Double.parseDouble(f[1]);
					final double scale = Double.parseDouble(f[2]), orientation = Double.parseDouble(f[3]);
					if (!Double.isFinite(x) || !Double.isFinite(y) || !(scale > 0) || Double.isInfinite(scale) || !Double
						.isFinite(orientation))
						throw OverlapLensException.atLine(file, n, "x, y, orientation must be finite and scale positive, got " +
							x + ", " + y + ", " + scale + ", " + orientation);
					out.add(new Feature(x, y, scale, orientation, d));
				}
				catch (final NumberFormatException e) {
					throw OverlapLensException.atLine(file, n, "not a number: " + e.getMessage());
				}
			}
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		return out;
	}
}
