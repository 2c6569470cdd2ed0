package org.overlaplens.synth;

import java.io.IOException;
import java.util.SplittableRandom;

import org.overlaplens.model.PointMap;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.Parallel;

/**
 * Renders the tiles of a synthetic montage. Tile pixel x_d (pixel centres at integer coordinates) holds
 * the specimen at offset + x_u(x_d), where x_u = {@link RadialDivisionModel#apply} is the report's eq. (1)-(2)
 * (distorted -> undistorted): so correcting a tile with the true model and placing it at its true offset
 * lines it up with the specimen. Each pixel averages ss x ss samples over its area (anti-aliasing), gets
 * Gaussian noise of its own (seeded per tile and row, so tiles are independent exposures and the result
 * does not depend on the thread count), and is quantised to 8 or 16 bit.
 * <p>
 * Memory: tiles are rendered in strips of {@link #STRIP_ROWS} rows, handed to a {@link StripSink} in
 * order; at most 2 strips per thread are alive, so 12288 px tiles need a few MB.
 */
public final class MontageSynthesizer {

	/** Rows per strip (also the TIFF RowsPerStrip of the tile writer). */
	public static final int STRIP_ROWS = 16;

	/** Receives a tile strip by strip, top to bottom, on the thread that called renderTile. */
	public interface StripSink {
		/** @param pixels rows x width grey values, unsigned (0..255 or 0..65535), row-major */
		void strip(int y0, int rows, short[] pixels) throws IOException;
	}

	private final Specimen specimen;
	private final PointMap model;
	private final int tileSize, tileHeight, bitDepth, supersampling;
	private final double noise;
	private final long seed;

	/**
	 * @param model distorted -> undistorted tile pixels (eq. 1-2), the same for every tile
	 * @param noise standard deviation of the Gaussian noise as a fraction of the full grey range
	 * @param bitDepth 8 or 16
	 * @param supersampling samples per pixel along each axis (1 = one sample at the pixel centre)
	 * @param seed seeds the noise
	 */
	public MontageSynthesizer(final Specimen specimen, final RadialDivisionModel model, final int tileSize,
		final double noise, final int bitDepth, final int supersampling, final long seed)
	{
		this(specimen, (PointMap) model, tileSize, noise, bitDepth, supersampling, seed);
	}

	/**
	 * The same with any distortion field (distorted -> undistorted tile pixels), e.g. a real calibration's
	 * {@link CalibrationField}.
	 */
	public MontageSynthesizer(final Specimen specimen, final PointMap model, final int tileSize,
		final double noise, final int bitDepth, final int supersampling, final long seed)
	{
		this(specimen, model, tileSize, tileSize, noise, bitDepth, supersampling, seed);
	}

	/** The same with tiles of tileSize (width) x tileHeight px. */
	public MontageSynthesizer(final Specimen specimen, final PointMap model, final int tileSize, final int tileHeight,
		final double noise, final int bitDepth, final int supersampling, final long seed)
	{
		if (bitDepth != 8 && bitDepth != 16) throw new IllegalArgumentException("bit depth must be 8 or 16");
		if (!(noise >= 0 && noise <= 1)) throw new IllegalArgumentException("noise must be in [0, 1]");
		if (supersampling < 1 || supersampling > 8) throw new IllegalArgumentException("supersampling must be 1 to 8");
		this.specimen = specimen;
		this.model = model;
		this.tileSize = tileSize;
		this.tileHeight = tileHeight;
		this.noise = noise;
		this.bitDepth = bitDepth;
		this.supersampling = supersampling;
		this.seed = seed;
	}

	public int maxValue() {
		return bitDepth == 8 ? 255 : 65535;
	}

	/** Renders one tile with {@code threads} threads, handing its strips to {@code sink} in order. */
	public void renderTile(final MontageGeometry.Tile tile, final int threads, final StripSink sink) throws IOException {
		final int strips = (tileHeight + STRIP_ROWS - 1) / STRIP_ROWS;
		// one Worker per thread (one in all with a single thread, which renders in the caller)
		final ThreadLocal<Worker> workers = ThreadLocal.withInitial(Worker::new);
		try (Parallel parallel = new Parallel(threads)) {
			parallel.inOrder(strips, s -> {
				final int y0 = s * STRIP_ROWS;
				return workers.get().render(tile, y0, Math.min(STRIP_ROWS, tileHeight - y0));
			}, (s, pixels) -> sink.strip(s * STRIP_ROWS, Math.min(STRIP_ROWS, tileHeight - s * STRIP_ROWS), pixels));
		}
	}

	/** Renders a whole tile into memory (row-major, unsigned values); for small tiles and tests. */
	public short[] renderTile(final MontageGeometry.Tile tile, final int threads) {
		final short[] out = new short[tileSize * tileHeight];
		try {
			renderTile(tile, threads, (y0, rows, pixels) -> System.arraycopy(pixels, 0, out, y0 * tileSize, pixels.length));
		}
		catch (final IOException e) {
			throw new IllegalStateException(e); // the in-memory sink does no I/O
		}
		return out;
	}

	/** Seed of the noise of one row of one tile: independent of how rows are shared among threads. */
	static long rowSeed(final long seed, final int tileIndex, final int row) {
		return LatticeNoise.mix(LatticeNoise.mix(seed * 0x9E3779B97F4A7C15L + tileIndex) + row * 0xC2B2AE3D27D4EB4FL);
	}

	/** Per-thread state: a specimen sampler and scratch. */
	private final class Worker {
		private final Specimen.Sampler sampler = specimen.sampler();
		private final double[] xu = new double[2];

		short[] render(final MontageGeometry.Tile tile, final int y0, final int rows) {
			final int w = tileSize, ss = supersampling;
			final short[] out = new short[rows * w];
			final double max = maxValue();
			final double sigma = noise * max;
			final double invCount = 1.0 / (ss * ss);
			for (int r = 0; r < rows; r++) {
				final int y = y0 + r;
				final SplittableRandom random = sigma > 0 ? new SplittableRandom(rowSeed(seed, tile.index, y)) : null;
				double spare = Double.NaN;
				for (int x = 0; x < w; x++) {
					double sum = 0;
					for (int b = 0; b < ss; b++) {
						final double yd = y + (b + 0.5) / ss - 0.5;
						for (int a = 0; a < ss; a++) {
							model.apply(x + (a + 0.5) / ss - 0.5, yd, xu);
							sum += sampler.value(tile.x + xu[0], tile.y + xu[1]);
						}
					}
					double v = sum * invCount * max;
					if (random != null) {
						// Marsaglia's polar method: two standard normals per accepted pair
						if (Double.isNaN(spare)) {
							double u, t, q;
							do {
								u = 2 * random.nextDouble() - 1;
								t = 2 * random.nextDouble() - 1;
								q = u * u + t * t;
							}
							while (q >= 1 || q == 0);
							final double f = Math.sqrt(-2 * Math.log(q) / q);
							v += sigma * u * f;
							spare = t * f;
						}
						else {
							v += sigma * spare;
							spare = Double.NaN;
						}
					}
					final long q = Math.round(v);
					out[r * w + x] = (short) (q < 0 ? 0 : q > max ? (int) max : (int) q);
				}
			}
			return out;
		}
	}
}
