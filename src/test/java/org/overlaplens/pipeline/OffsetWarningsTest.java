package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.match.OffsetSolver;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.OverlapFinder;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;

class OffsetWarningsTest {

	/** A 2x2 block of 100 px tiles with 20 px overlaps (no images are read). */
	private static List<TrakEM2Patch> block(final Path dir) {
		final List<TrakEM2ProjectCreator.NewPatch> p = new ArrayList<>();
		for (int r = 0; r < 2; r++) for (int c = 0; c < 2; c++)
			p.add(new TrakEM2ProjectCreator.NewPatch("t" + r + c, "t" + r + c + ".tif", 100, 100, 0, 0, 255, 80 * c, 80 * r));
		final Path xml = dir.resolve("p.xml");
		AtomicFiles.write(xml, TrakEM2ProjectCreator.encode("p", p));
		return TrakEM2ProjectReader.read(xml).patches();
	}

	private static List<Overlap> overlaps(final List<TrakEM2Patch> patches) {
		final List<TileGeometry> tiles = new ArrayList<>();
		for (final TrakEM2Patch p : patches) tiles.add(new TileGeometry(p.oid, p.oWidth, p.oHeight, p.affine()));
		return OverlapFinder.pairs(tiles, 16 * 16);
	}

	@Test
	void aTileLeftOutOfTheFitIsNamedAndSaidToGetTheCorrection(@TempDir final Path dir) {
		// issue 13: two tiles had no matches, the fit went on without them and said nothing
		final List<TrakEM2Patch> patches = block(dir);
		final List<Overlap> ov = overlaps(patches);
		final List<List<PointMatch>> pairs = new ArrayList<>();
		final List<String> fitted = new ArrayList<>();
		for (final Overlap o : ov) {
			final boolean withTile3 = o.involves(3);
			pairs.add(withTile3 ? Collections.<PointMatch> emptyList() : Collections.nCopies(40, new PointMatch("a", 0, 0,
				"b", 0, 0)));
		}
		for (int i = 0; i < 3; i++) fitted.add(patches.get(i).oid);
		final List<String> w = OffsetWarnings.leftOut(fitted, patches, ov, pairs);
		assertEquals(1, w.size(), w.toString());
		final TrakEM2Patch p = patches.get(3);
		assertTrue(w.get(0).startsWith("tile " + p.title + " (oid " + p.oid + ") is left out of the fit: none of its " +
			"overlaps has matches (with " + patches.get(0).title + " (oid " + patches.get(0).oid + "): 0"), w.get(0));
		assertFalse(w.get(0).contains("T0"), "no index-style pair names beside the oids: " + w.get(0));
		assertTrue(w.get(0).endsWith("corrected.xml still gives it the correction, as all tiles come from one camera"),
			w.get(0));
		assertTrue(OffsetWarnings.leftOut(Arrays.asList(patches.get(0).oid, patches.get(1).oid, patches.get(2).oid, p.oid),
			patches, ov, pairs).isEmpty());
	}

	@Test
	void ambiguousAndInconsistentPairsAreNamed(@TempDir final Path dir) {
		final List<TrakEM2Patch> patches = block(dir);
		final List<Overlap> ov = overlaps(patches);
		final int[] a = new int[ov.size()], b = new int[ov.size()];
		final List<TranslationEstimate> e = new ArrayList<>();
		for (int k = 0; k < ov.size(); k++) {
			a[k] = ov.get(k).index(0);
			b[k] = ov.get(k).index(1);
			e.add(new TranslationEstimate(0, 0, 100, 90, 0.3));
		}
		e.set(0, new TranslationEstimate(0, 0, 100, 90, 0.3, Collections.singletonList(new double[] { 50, 0, 80 })));
		final OffsetSolver.Solution s = OffsetSolver.consistent(4, 0, a, b, e, 20);
		final List<String> w = OffsetWarnings.of(s, ov, patches);
		assertEquals(1, w.size(), w.toString());
		assertTrue(w.get(0).startsWith("pair " + patches.get(a[0]).title + " (oid " + patches.get(a[0]).oid + ") - " +
			patches.get(b[0]).title + " (oid " + patches.get(b[0]).oid + "): the offset histogram has 2 comparable peaks"),
			w.get(0));
		assertTrue(w.get(0).contains("took the one nearest the project's offset, a correction of (+0.0, +0.0) px; the " +
			"others are at (+50.0, +0.0)"), w.get(0));
	}

	/**
	 * Loops that do not close with one clear peak per pair are a strong lens, not a period (a 2x2 of 1280 px tiles
	 * with K = 2e-8 was refused as "ambiguous" by 8.7 px): a warning; with comparable peaks, a refusal.
	 */
	@Test
	void unclosedLoopsAreRefusedOnlyWhereAPairHasComparablePeaks(@TempDir final Path dir) {
		final List<TrakEM2Patch> patches = block(dir);
		final List<Overlap> ov = overlaps(patches);
		final int[] a = new int[ov.size()], b = new int[ov.size()];
		final List<TranslationEstimate> lens = new ArrayList<>(), periodic = new ArrayList<>();
		for (int k = 0; k < ov.size(); k++) {
			a[k] = ov.get(k).index(0);
			b[k] = ov.get(k).index(1);
			// the two diagonal pairs off by 20 px each, in opposite directions: no one pair explains it
			final boolean diagonal = a[k] + b[k] == 3 && a[k] != b[k] && Math.abs(a[k] - b[k]) != 1 || a[k] == 1 && b[k] == 2;
			final double d = diagonal ? (a[k] == 0 ? 20 : -20) : 0;
			lens.add(new TranslationEstimate(d, 0, 100, 90, 0.3));
			// the same, where a diagonal pair's histogram also has a comparable peak (that nothing predicts)
			periodic.add(diagonal ? new TranslationEstimate(d, 0, 100, 90, 0.3, Collections.singletonList(new double[] {
				d + 300, 0, 85 })) : new TranslationEstimate(0, 0, 100, 90, 0.3));
		}
		final OffsetSolver.Solution s = OffsetSolver.consistent(4, 0, a, b, lens, 20);
		assertFalse(s.unresolved.isEmpty(), "the loops do not close: " + s.inconsistent);
		assertEquals(null, OffsetWarnings.unresolved(s, ov, patches));
		final List<String> w = OffsetWarnings.of(s, ov, patches);
		assertTrue(w.stream().anyMatch(x -> x.contains("a strong lens distortion")), w.toString());
		final OffsetSolver.Solution p = OffsetSolver.consistent(4, 0, a, b, periodic, 20);
		assertFalse(p.unresolved.isEmpty(), p.inconsistent.toString());
		final String refusal = OffsetWarnings.unresolved(p, ov, patches);
		assertTrue(refusal != null && refusal.startsWith("the offsets are ambiguous"), refusal);
	}
}
