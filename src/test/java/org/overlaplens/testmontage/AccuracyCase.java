package org.overlaplens.testmontage;

import java.io.IOException;
import java.nio.file.Path;

import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.synth.MontageTruth;

/**
 * The montages of the accuracy benchmark and tests, each renderable by this package's renderer and (where
 * it can express the case) by the synth package, with the truth that estimate's result is scored against.
 * Distortion relative to the tile as in the report (K = 2e-11 at 12288 px) unless the case says otherwise.
 */
enum AccuracyCase {
	DEFAULT("default: 2x2, report K, centre near the middle, offsets 4 px off"),
	K_ZERO("K = 0"),
	K_NEGATIVE("K < 0 (-report K)"),
	K_STRONG("strong K (8 x report K)"),
	CENTRE_OUTSIDE("centre outside the tile (-0.3 w, 0.45 h)"),
	OFFSETS_40("offsets in the project 40 px off"),
	TWO_TILES("2 tiles only (2x1)"),
	NON_SQUARE("non-square tiles (w x 3/4 w)"),
	BIT16("16-bit tiles");

	final String description;

	AccuracyCase(final String description) {
		this.description = description;
	}

	/** The renderers compared. */
	enum Renderer { TESTMONTAGE, SYNTH }

	/** True K, centre and the project to estimate; referenceK scales errors of K (|K|, or the report's K for K = 0). */
	static final class Montage {
		final Path project;
		final double k, centerX, centerY, referenceK;

		Montage(final Path project, final double k, final double centerX, final double centerY, final double referenceK) {
			this.project = project;
			this.k = k;
			this.centerX = centerX;
			this.centerY = centerY;
			this.referenceK = referenceK;
		}
	}

	/** synth makes square tiles only. */
	boolean supports(final Renderer r) {
		return r == Renderer.TESTMONTAGE || this != NON_SQUARE;
	}

	Montage render(final Renderer renderer, final int tile, final long seed, final EmTextures textures, final Path dir)
		throws IOException
	{
		final int w = tile, h = this == NON_SQUARE ? tile * 3 / 4 : tile;
		final double ref = MontageRenderer.reportK(w, h);
		final double k = this == K_ZERO ? 0 : this == K_NEGATIVE ? -ref : this == K_STRONG ? 8 * ref : ref;
		final double cx = this == CENTRE_OUTSIDE ? -0.3 * w : 0.53 * w, cy = this == CENTRE_OUTSIDE ? 0.45 * h : 0.46 * h;
		final double offsetError = this == OFFSETS_40 ? 40 : 4;
		final int columns = 2, rows = this == TWO_TILES ? 1 : 2, bits = this == BIT16 ? 16 : 8;
		if (renderer == Renderer.TESTMONTAGE) {
			final MontageRenderer.Options o = new MontageRenderer.Options();
			o.tileWidth = w;
			o.tileHeight = h;
			o.columns = columns;
			o.rows = rows;
			o.k = k;
			o.centerX = cx;
			o.centerY = cy;
			o.offsetError = offsetError;
			o.bitDepth = bits;
			o.seed = seed;
			o.textures = textures;
			final RenderedMontage m = MontageRenderer.render(o, dir);
			return new Montage(m.project, m.k, m.centerX, m.centerY, k != 0 ? Math.abs(k) : ref);
		}
		if (!supports(renderer)) throw new IllegalArgumentException(this + " cannot be rendered by synth");
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir;
		s.tile = tile;
		s.columns = columns;
		s.rows = rows;
		s.k = k;
		s.center = new double[] { cx, cy };
		s.offsetError = offsetError;
		s.bitDepth = bits;
		s.seed = seed;
		s.threads = 1;
		final MontageTruth t = SynthPipeline.run(s).truth;
		return new Montage(dir.resolve(SynthPipeline.PROJECT), t.k, t.centerX, t.centerY, k != 0 ? Math.abs(k) : ref);
	}
}
