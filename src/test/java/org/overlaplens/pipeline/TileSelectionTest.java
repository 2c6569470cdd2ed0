package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;

class TileSelectionTest {

	@TempDir
	Path dir;

	/** A project whose one layer sits at the given z (as text). */
	private TrakEM2Project atZ(final String... zs) throws Exception {
		final Path p = dir.resolve("p.xml");
		AtomicFiles.write(p, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 100, 80, 0,
			0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 100, 80, 0, 0, 255, 90, 0))));
		String text = new String(Files.readAllBytes(p), StandardCharsets.ISO_8859_1);
		final int start = text.indexOf("<t2_layer "), end = text.indexOf("</t2_layer>") + "</t2_layer>".length();
		final String layer = text.substring(start, end);
		final StringBuilder layers = new StringBuilder();
		for (int i = 0; i < zs.length; i++)
			layers.append(layer.replace("z=\"0.0\"", "z=\"" + zs[i] + "\"").replace("oid=\"", "oid=\"" + (i + 1) + "0"))
				.append('\n');
		text = text.substring(0, start) + layers + text.substring(end);
		Files.write(p, text.getBytes(StandardCharsets.ISO_8859_1));
		return TrakEM2ProjectReader.read(p);
	}

	@Test
	void aLayerIsFoundByTheNearestZWithinATolerance() throws Exception {
		final TrakEM2Project p = atZ("0.30000000000000004", "1.0");
		assertEquals(0.30000000000000004, TileSelection.choose(p, 0.3, null, p.file).layer.z);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, 0.3001,
			null, p.file));
		assertTrue(e.getMessage().contains("no layer with z=0.3001 (layers: z=0.30000000000000004, 1)"), e.getMessage());
	}

	@Test
	void twoLayersThatCloseAreAmbiguous() throws Exception {
		final TrakEM2Project p = atZ("0.30000000000000004", "0.29999999999999993");
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, 0.3, null,
			p.file));
		assertTrue(e.getMessage().contains("ambiguous") && e.getMessage().contains("0.29999999999999993"), e.getMessage());
		// an exact z is no ambiguity
		assertEquals(0.29999999999999993, TileSelection.choose(p, 0.29999999999999993, null, p.file).layer.z);
	}
	/** A 3x3 grid of 100 x 80 px patches, 10 px overlaps, in row-major document order; titles t<r><c>. */
	private TrakEM2Project grid() throws Exception {
		final Path p = dir.resolve("grid.xml");
		final java.util.List<TrakEM2ProjectCreator.NewPatch> ps = new java.util.ArrayList<>();
		for (int r = 0; r < 3; r++) for (int c = 0; c < 3; c++)
			ps.add(new TrakEM2ProjectCreator.NewPatch("t" + r + c, "img_" + r + c + ".tif", 100, 80, 0, 0, 255, 90 * c,
				70 * r));
		AtomicFiles.write(p, TrakEM2ProjectCreator.encode("g", ps));
		return TrakEM2ProjectReader.read(p);
	}

	/** issue 16: --tiles takes indices, oid:N, image file names and titles, mixed; the first listed is fixed. */
	@Test
	void tilesByIndexOidFileNameOrTitle() throws Exception {
		final TrakEM2Project p = grid();
		final java.util.List<org.overlaplens.trakem2.TrakEM2Patch> all = p.layers().get(0).patches();
		final String oid4 = all.get(4).oid;
		final TileSelection s = TileSelection.choose(p, null, null, Arrays.asList("oid:" + oid4, "img_01.tif", "t10",
			"0"), p.file);
		assertEquals("[4, 1, 3, 0]", Arrays.toString(s.indices));
		assertEquals(oid4, s.patches.get(0).oid);
		String e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, null, null, Arrays.asList(
			"img_99.tif", "0"), p.file)).getMessage();
		assertTrue(e.contains("'img_99.tif' names no patch of layer z=0") && e.contains("--list-tiles"), e);
		e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, null, null, Arrays.asList("oid:x",
			"0"), p.file)).getMessage();
		assertTrue(e.contains("no such oid"), e);
		e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, null, null, Arrays.asList("t00",
			"0"), p.file)).getMessage();
		assertTrue(e.contains("lists index 0 (patch " + all.get(0).oid + ") twice"), e);
		// an index out of range that is an oid: the message says how to write the oid
		final int oid = Integer.parseInt(all.get(8).oid);
		e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, null, new int[] { 0, oid }, p.file))
			.getMessage();
		assertTrue(e.contains("out of range") && e.contains("patch oid " + oid + " is oid:" + oid), e);
	}

	@Test
	void twoPatchesWithOneTitleAreAmbiguous() throws Exception {
		final Path f = dir.resolve("same.xml");
		AtomicFiles.write(f, TrakEM2ProjectCreator.encode("s", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("same", "a.tif", 100, 80,
			0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("same", "b.tif", 100, 80, 0, 0, 255, 90, 0))));
		final TrakEM2Project p = TrakEM2ProjectReader.read(f);
		final String e = assertThrows(OverlapLensException.class, () -> TileSelection.choose(p, null, null, Arrays
			.asList("same", "a.tif"), p.file)).getMessage();
		assertTrue(e.contains("'same' names 2 patches") && e.contains("oid:N"), e);
	}

	/** estimate --list-tiles: index, oid, file, position, size, title; and the block the analyses would use. */
	@Test
	void listingShowsEveryPatchAndTheCentralBlock() throws Exception {
		final TrakEM2Project p = grid();
		final java.util.List<String> l = TileSelection.listing(p.file, null);
		assertEquals("grid.xml: layer z=0, 9 patches", l.get(0));
		assertEquals(Arrays.asList("index", "oid", "file", "x", "y", "width", "height", "title"), Arrays.asList(l.get(1)
			.trim().split("\\s+")));
		final String oid5 = p.layers().get(0).patches().get(5).oid;
		assertEquals(Arrays.asList("5", oid5, "img_12.tif", "180", "70", "100", "80", "t12"), Arrays.asList(l.get(7)
			.trim().split("\\s+")));
		assertEquals(2 + 9 + 1, l.size());
		// the 3x3's four blocks are equally near its centre: the first, 0,1,3,4
		assertTrue(l.get(11).startsWith("Figure 1 and Table 2 would use indices 0,1,3,4 (oids "), l.get(11));
	}
}
