package org.overlaplens.synth;

/**
 * A synthetic EM specimen: a continuous, deterministic function of world coordinates (pixels of the
 * stitched montage) giving an intensity in [0, 1], so that every tile samples the same tissue.
 * <p>
 * Layers, all with soft profiles (at least ~0.7 px wide) so that sampling once per pixel does not alias:
 * <ul>
 * <li>smooth background (value noise at 170 and 640 px) and a fine grain of the cytoplasm (2-9 px);</li>
 * <li>cell membranes: dark thin lines along the edges of two Voronoi tessellations (cells ~150 px and,
 * in patches, ~50 px), with the plane warped by smooth noise so the edges curve; each cell has its own
 * cytoplasm tone;</li>
 * <li>mitochondria: elongated ellipses (25-80 px long) with a dark outer membrane and striped cristae;</li>
 * <li>vesicles: small dark rings and dense-core dots (2-5 px radius) in clusters;</li>
 * <li>granules: scattered dark dots of ~1 px (ribosome-like), sharp blobs for feature detectors;</li>
 * <li>optionally a detail layer of real EM texture ({@link TextureLayer}).</li>
 * </ul>
 * Every object is found from a hashed lattice cell around the sample (and a sampler caches the cells it
 * read last), so a sample costs a fixed few dozen operations whatever the size of the montage. Immutable
 * and thread-safe; each thread evaluates it through its own {@link #sampler()}.
 */
public final class Specimen {

	/** Cell sizes of the two tessellations and of the mitochondria, vesicle and granule lattices (px). */
	static final double BIG_CELL = 150, SMALL_CELL = 48, MITO_CELL = 256, VESICLE_CELL = 16,
		GRANULE_CELL = 8;
	/** Membrane half-width profiles (Gaussian sigma, px) and how far they matter. */
	static final double BIG_MEMBRANE = 1.5, SMALL_MEMBRANE = 1.1, MEMBRANE_CUTOFF = 6;

	private final long seed;
	/** Single-channel noise (grain, vesicle clusters); 3-channel at 170 px (warp x, warp y, tone);
	 * 2-channel at 640 px (background, where thin neurites are); 2-channel at 41 px (their fine warp). */
	private final LatticeNoise noise, low3, coarse2, fine2;
	/** The cytoplasm's fine grain (octaves of 2.3 and 8.7 px) baked into one table at 1 px. */
	private final LatticeNoise grain;
	private final TextureLayer texture;
	private final double textureStrength;

	public Specimen(final long seed) {
		this(seed, null, 0);
	}

	/**
	 * @param texture optional detail layer (null for none)
	 * @param textureStrength relative contrast of the detail layer (e.g. 0.25)
	 */
	public Specimen(final long seed, final TextureLayer texture, final double textureStrength) {
		this.seed = seed;
		this.noise = new LatticeNoise(LatticeNoise.mix(seed ^ 0x5EED5EEDL), 1);
		this.low3 = new LatticeNoise(LatticeNoise.mix(seed ^ 0x10A3L), 3);
		this.coarse2 = new LatticeNoise(LatticeNoise.mix(seed ^ 0xC0A2L), 2);
		this.fine2 = new LatticeNoise(LatticeNoise.mix(seed ^ 0xF1E2L), 2);
		this.grain = LatticeNoise.baked(noise, new double[] { 2.3, 8.7 }, new double[] { 0.07, 0.1 });
		this.texture = texture;
		this.textureStrength = texture == null ? 0 : textureStrength;
	}

	public long seed() {
		return seed;
	}

	public boolean hasTexture() {
		return texture != null;
	}

	/** A sampler for one thread (it holds scratch space). */
	public Sampler sampler() {
		return new Sampler();
	}

	/** Evaluates the specimen; not thread-safe, one per thread. */
	public final class Sampler {

		private final VoronoiCells big = new VoronoiCells(BIG_CELL, MEMBRANE_CUTOFF, seed * 31 + 11);
		private final VoronoiCells small = new VoronoiCells(SMALL_CELL, MEMBRANE_CUTOFF, seed * 31 + 13);
		private final double[] ch = new double[3];
		private final LatticeNoise.Cursor low3At = low3.new Cursor(), coarse2At = coarse2.new Cursor(),
			fine2At = fine2.new Cursor();
		// results of the last tessellation query
		private double edge, tone;

		private Sampler() {}

		/** The specimen's intensity at world point (x, y), in [0, 1] (bright background, dark membranes). */
		public double value(final double x, final double y) {
			final LatticeNoise n = noise;
			final double[] c = ch;
			// smooth warp: curved membranes instead of straight Voronoi edges
			low3At.values(x * (1 / 170.0), y * (1 / 170.0), c);
			final double wx = x + 38 * c[0], wy = y + 38 * c[1];
			double v = 0.68 + 0.035 * c[2];
			coarse2At.values(x * (1 / 640.0), y * (1 / 640.0), c);
			v += 0.06 * c[0];
			final double patch = c[1];
			// fine grain of the cytoplasm
			v += grain.linear(x, y);

			// big cells: membrane and cytoplasm tone
			tessellate(big, wx, wy);
			v += 0.08 * tone;
			double membrane = 0.62 * bump(edge * (1 / BIG_MEMBRANE));

			// small cells (bundles of thin neurites) only in patches of the plane
			if (patch > -0.1) {
				final double w = Math.min(1, (patch + 0.1) * 5);
				// a finer warp of its own, so thin neurites curve too
				fine2At.values(x * (1 / 41.0), y * (1 / 41.0), c);
				tessellate(small, wx + 9 * c[0], wy + 9 * c[1]);
				v += 0.05 * w * tone;
				membrane = Math.max(membrane, 0.5 * w * bump(edge * (1 / SMALL_MEMBRANE)));
			}

			// mitochondria replace the cytoplasm (and the membranes) inside them
			final double inside = mitochondrion(x, y);
			if (inside > 0) {
				membrane *= 1 - mitoInside;
				v = v * (1 - mitoInside) + mitoValue * mitoInside;
				v *= 1 - mitoMembrane;
			}
			v *= 1 - membrane;
			v *= 1 - vesicles(x, y, n);
			v *= 1 - granules(x, y);

			if (texture != null) v *= 1 + textureStrength * texture.value(x, y);
			return v < 0 ? 0 : v > 1 ? 1 : v;
		}

		/** Sets {@link #edge} and {@link #tone} from one of the two tessellations at (x, y). */
		private void tessellate(final VoronoiCells t, final double x, final double y) {
			t.query(x, y);
			edge = t.edge;
			tone = t.tone;
		}

		private double mitoInside, mitoValue, mitoMembrane;

		/** Sets mitoInside/mitoValue/mitoMembrane for (x, y); returns mitoInside + mitoMembrane (0 if none). */
		private double mitochondrion(final double x, final double y) {
			final int cx = (int) Math.floor(x * (1 / MITO_CELL)), cy = (int) Math.floor(y * (1 / MITO_CELL));
			if (cx != mitoCellX || cy != mitoCellY) loadMitochondrion(cx, cy);
			if (!mitoHere) return 0;
			final double dx = x - mX, dy = y - mY;
			if (Math.abs(dx) > mMargin || Math.abs(dy) > mMargin) return 0;
			final double u = dx * mCos + dy * mSin, w = -dx * mSin + dy * mCos;
			final double q2 = u * u * mInvA2 + w * w * mInvB2;
			if (q2 > mOuter2) return 0;
			final double rho = (Math.sqrt(q2) - 1) * mB; // ~ signed distance to the outline (px)
			mitoInside = smoothstep((2 - rho) * 0.25);
			mitoMembrane = 0.5 * bump(rho * (1 / 1.3));
			// cristae: wavy lamellae across the long axis
			final double cristae = wave(u * (1 / 7.5) + 0.3 * wave(w * (1 / 31.0) + mPhase) + mPhase);
			mitoValue = 0.47 + 0.12 * cristae;
			return mitoInside + mitoMembrane;
		}

		// the mitochondrion of the last query's cell (at most one per cell, inside it)
		private int mitoCellX = Integer.MIN_VALUE, mitoCellY = Integer.MIN_VALUE;
		private boolean mitoHere;
		private double mX, mY, mMargin, mCos, mSin, mInvA2, mInvB2, mB, mOuter2, mPhase;

		private void loadMitochondrion(final int cx, final int cy) {
			mitoCellX = cx;
			mitoCellY = cy;
			final long h = LatticeNoise.cell(cx, cy, seed * 31 + 17);
			mitoHere = LatticeNoise.unit(h, 48) <= 0.45;
			final long h2 = LatticeNoise.mix(h);
			final double a = 25 + 55 * LatticeNoise.unit(h2, 0), b = 11 + 0.2 * a * LatticeNoise.unit(h2, 16) + 4;
			mMargin = a + 6;
			mX = cx * MITO_CELL + mMargin + (MITO_CELL - 2 * mMargin) * LatticeNoise.unit(h, 0);
			mY = cy * MITO_CELL + mMargin + (MITO_CELL - 2 * mMargin) * LatticeNoise.unit(h, 16);
			// long-axis direction, any angle in (-90, 90] degrees: (cos, sin) = ((1 - t^2), 2t) / (1 + t^2)
			final double tt = 2 * LatticeNoise.unit(h2, 32) - 1, norm = 1 / (1 + tt * tt);
			mCos = (1 - tt * tt) * norm;
			mSin = 2 * tt * norm;
			mInvA2 = 1 / (a * a);
			mInvB2 = 1 / (b * b);
			mB = b;
			final double outer = 1 + 5 / b;
			mOuter2 = outer * outer;
			mPhase = LatticeNoise.unit(h, 32);
		}

		/**
		 * Darkening by granules (ribosome-like dark dots, Gaussian sigma 0.8-1.2 px) scattered over the
		 * plane: sharp blobs that SIFT localises well. One possible granule per lattice cell of
		 * GRANULE_CELL px, anywhere in it; a granule reaches under half a cell, so 2x2 cells suffice.
		 */
		private double granules(final double x, final double y) {
			final int cx = (int) Math.floor(x * (1 / GRANULE_CELL) - 0.5), cy = (int) Math.floor(y * (1 / GRANULE_CELL) - 0.5);
			if (cx != granuleX || cy != granuleY) {
				granuleX = cx;
				granuleY = cy;
				granules = 0; // keep only the cells that hold a granule
				for (int j = 0; j <= 1; j++) for (int i = 0; i <= 1; i++) {
					final long h = LatticeNoise.cell(cx + i, cy + j, seed * 31 + 23);
					if (LatticeNoise.unit(h, 48) >= 0.3) continue;
					final int k = granules++;
					gX[k] = (cx + i + LatticeNoise.unit(h, 0)) * GRANULE_CELL;
					gY[k] = (cy + j + LatticeNoise.unit(h, 16)) * GRANULE_CELL;
					gInvSigma[k] = 1 / (0.8 + 0.4 * LatticeNoise.unit(h, 32));
					gDepth[k] = 0.15 + 0.25 * LatticeNoise.unit(h, 40);
				}
			}
			double dark = 0;
			for (int k = 0; k < granules; k++) {
				final double dx = (x - gX[k]) * gInvSigma[k], dy = (y - gY[k]) * gInvSigma[k];
				final double t2 = dx * dx + dy * dy;
				if (t2 >= 8) continue;
				final double u = 1 - t2 * 0.125, u2 = u * u; // bump() of the distance
				dark = Math.max(dark, gDepth[k] * u2 * u2);
			}
			return dark;
		}

		private int granuleX = Integer.MIN_VALUE, granuleY = Integer.MIN_VALUE, granules;
		private final double[] gX = new double[4], gY = new double[4], gInvSigma = new double[4], gDepth = new double[4];

		/**
		 * Darkening (0..~0.55) by vesicles near (x, y): rings and dense-core dots, clustered. Each lattice
		 * cell may hold one vesicle centred anywhere in it; a vesicle reaches at most half a cell, so only
		 * the 2x2 cells nearest to the sample matter. A vesicle shows where the smooth cluster density at its
		 * cell exceeds the cell's random threshold (fading in over a narrow band of density).
		 */
		private double vesicles(final double x, final double y, final LatticeNoise n) {
			final int cx = (int) Math.floor(x * (1 / VESICLE_CELL) - 0.5), cy = (int) Math.floor(y * (1 / VESICLE_CELL) - 0.5);
			if (cx != vesicleX || cy != vesicleY) loadVesicles(cx, cy, n);
			double dark = 0;
			for (int k = 0; k < 4; k++) {
				final double show = vShow[k];
				if (show <= 0) continue;
				final double dx = x - vX[k], dy = y - vY[k], d2 = dx * dx + dy * dy;
				final double r = vR[k];
				if (d2 > (r + 3) * (r + 3)) continue;
				final double d = Math.sqrt(d2);
				final double v = vCore[k] ? 0.5 * smoothstep((r + 1.2 - d) * (1 / 2.4)) // dense core
					: 0.55 * bump((d - r) * (1 / 0.75));
				dark = Math.max(dark, show * v);
			}
			return dark;
		}

		// the 2x2 vesicle cells of the last query: centre, radius, visibility, kind
		private int vesicleX = Integer.MIN_VALUE, vesicleY = Integer.MIN_VALUE;
		private final double[] vX = new double[4], vY = new double[4], vR = new double[4], vShow = new double[4];
		private final boolean[] vCore = new boolean[4];

		private void loadVesicles(final int cx, final int cy, final LatticeNoise n) {
			vesicleX = cx;
			vesicleY = cy;
			for (int j = 0, k = 0; j <= 1; j++) for (int i = 0; i <= 1; i++, k++) {
				final long h = LatticeNoise.cell(cx + i, cy + j, seed * 31 + 19);
				vX[k] = (cx + i + LatticeNoise.unit(h, 0)) * VESICLE_CELL;
				vY[k] = (cy + j + LatticeNoise.unit(h, 16)) * VESICLE_CELL;
				vR[k] = 2.2 + 2.3 * LatticeNoise.unit(h, 32);
				vCore[k] = (h & 7) == 0;
				final double density = 0.09 + Math.max(0, Math.min(0.8,
					(n.value((cx + i + 0.5) * (VESICLE_CELL / 230.0), (cy + j + 0.5) * (VESICLE_CELL / 230.0), 8) - 0.15) * 2.2));
				vShow[k] = smoothstep((density - LatticeNoise.unit(h, 48)) * (1 / 0.03));
			}
		}
	}

	/** A Gaussian-like bump exp(-t^2/2) ~ (1 - t^2/8)^4, exactly 0 beyond |t| = 2.83 (and C3 there). */
	static double bump(final double t) {
		final double u = 1 - t * t * 0.125;
		if (u <= 0) return 0;
		final double u2 = u * u;
		return u2 * u2;
	}

	/** 0 below 0, 1 above 1, smooth (C1) in between. */
	static double smoothstep(final double t) {
		if (t <= 0) return 0;
		if (t >= 1) return 1;
		return t * t * (3 - 2 * t);
	}

	/** A smooth periodic wave of period 1 in [-1, 1] (a smoothed triangle; cheaper than a cosine). */
	static double wave(final double t) {
		final double tri = Math.abs(2 * (t - Math.floor(t)) - 1);
		return 2 * tri * tri * (3 - 2 * tri) - 1;
	}
}
