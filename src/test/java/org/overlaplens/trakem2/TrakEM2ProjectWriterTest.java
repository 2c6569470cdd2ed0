package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.PointMap;
import org.overlaplens.util.AtomicFiles;

class TrakEM2ProjectWriterTest {

	/** The corrected project written as apply writes it (through AtomicFiles); returns its mipmaps_folder. */
	private static String writeCorrected(final TrakEM2Project p, final Map<String, CoordinateTransformSpec> cts,
		final Path out)
	{
		return writeCorrected(p, cts, out, false);
	}

	private static String writeCorrected(final TrakEM2Project p, final Map<String, CoordinateTransformSpec> cts,
		final Path out, final boolean replaceLens)
	{
		final TrakEM2ProjectWriter.Corrected c = TrakEM2ProjectWriter.prepare(p, cts, out, replaceLens);
		AtomicFiles.writeBytes(out, c.bytes);
		return c.mipmapsFolder;
	}

	/** The relinked project written as undistort writes it. */
	private static String writeRelinked(final TrakEM2Project p, final Map<String, Path> images, final Path out) {
		final TrakEM2ProjectWriter.Corrected c = TrakEM2ProjectWriter.relinked(p, images, out);
		AtomicFiles.writeBytes(out, c.bytes);
		return c.mipmapsFolder;
	}

	@TempDir
	Path dir;

	private static CoordinateTransformSpec lens(final int w, final int h) {
		final NonLinearTransform t = NonLinearTransformFit.fit(RadialDivisionModel.exact(w, h, 3e-8, w / 2.0, h / 2.0), w, h,
			5).transform;
		return CoordinateTransformSpec.ict(NonLinearTransform.CLASS_NAME, t.format());
	}

	private Path copyOfRhizo() throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(TrakEM2ProjectReaderTest.RHIZO), "../shared/data absent: skipping");
		final Path in = dir.resolve("rhizo.xml");
		Files.copy(TrakEM2ProjectReaderTest.RHIZO, in);
		return in;
	}

	@Test
	void unchangedRoundTripIsByteIdentical() throws Exception {
		final Path in = copyOfRhizo();
		final Path out = dir.resolve("same.xml");
		writeCorrected(TrakEM2ProjectReader.read(in), Collections.emptyMap(), out);
		assertArrayEquals(Files.readAllBytes(in), Files.readAllBytes(out));
	}

	@Test
	void correctedRhizoDiffersOnlyWhereAllowed() throws Exception {
		final Path in = copyOfRhizo();
		final TrakEM2Project p = TrakEM2ProjectReader.read(in);
		final Map<String, CoordinateTransformSpec> cts = new LinkedHashMap<>();
		for (final TrakEM2Patch patch : p.patches()) cts.put(patch.oid, lens(patch.oWidth, patch.oHeight));
		final Path out = dir.resolve("corrected.xml");
		writeCorrected(p, cts, out);

		final List<String> a = Arrays.asList(new String(Files.readAllBytes(in), StandardCharsets.ISO_8859_1).split("\n", -1));
		final List<String> b = Arrays.asList(new String(Files.readAllBytes(out), StandardCharsets.ISO_8859_1).split("\n", -1));
		// every added line is a new CT child; the remaining lines pair up with the input's
		int added = 0, changed = 0, transformLines = 0;
		int i = 0;
		for (final String lb : b) {
			if (lb.trim().startsWith("<ict_transform class=\"lenscorrection.NonLinearTransform\" data=\"5 21 ")) {
				added++;
				continue;
			}
			final String la = a.get(i++);
			if (la.equals(lb)) continue;
			changed++;
			final String key = la.trim().split("=")[0];
			assertEquals(key, lb.trim().split("=")[0]);
			assertTrue(Arrays.asList("width", "height", "transform", "unuid", "mipmaps_folder").contains(key),
				"unexpected change: " + la + " -> " + lb);
			if (key.equals("transform")) transformLines++;
		}
		assertEquals(a.size(), i);
		assertEquals(5, added);
		assertEquals(5, transformLines);
		assertTrue(changed <= 5 * 3 + 2 && changed >= 5 + 2, "changed " + changed);

		final TrakEM2Project q = TrakEM2ProjectReader.read(out);
		assertNotEquals(p.unuid, q.unuid);
		assertEquals("trakem2." + q.unuid + "/trakem2.mipmaps/", q.mipmapsFolder);
		for (int k = 0; k < 5; k++) {
			final TrakEM2Patch before = p.patches().get(k), after = q.patches().get(k);
			assertEquals(1, after.transforms.size());
			assertEquals(cts.get(before.oid).data, after.transforms.get(0).data);
			final TransformBoundingBox box = TransformBoundingBox.of(CoordinateTransforms.toPointMap(after.transforms.get(0)),
				before.oWidth, before.oHeight, before.mres);
			assertEquals(box.width, after.width);
			assertEquals(box.height, after.height);
			final double[] a0 = before.affine(), a1 = after.affine();
			assertEquals(a0[4] + box.x, a1[4]);
			assertEquals(a0[5] + box.y, a1[5]);
			// the correction moves the corners inwards by more than a pixel (K > 0 shrinks)
			assertTrue(box.x >= 1 && box.width < before.oWidth - 2, box.toString());
		}
		// same input, same correction -> same bytes (the unuid is derived, not random)
		final Path again = dir.resolve("again.xml");
		writeCorrected(p, cts, again);
		assertArrayEquals(Files.readAllBytes(out), Files.readAllBytes(again));
		// the hunt: apply --replace and --append from one input into one folder shared one unuid, so both
		// projects named one mipmaps folder
		final TrakEM2Project replaced = TrakEM2ProjectReader.read(Files.write(dir.resolve("replaced.xml"),
			TrakEM2ProjectWriter.prepare(p, cts, dir.resolve("replaced.xml"), true).bytes));
		assertNotEquals(q.unuid, replaced.unuid, "--replace and --append write different projects");
		assertNotEquals(q.mipmapsFolder, replaced.mipmapsFolder);
	}

	@Test
	void existingCtBecomesAListAndTheBoxIsRecomputed() throws Exception {
		// patch 5 holds an AffineModel2D that shifts by (20, 10) and scales x by 2; its box is in the XML
		final String oldCt = "<ict_transform class=\"mpicbg.trakem2.transform.AffineModel2D\" data=\"2.0 0.0 0.0 1.0 20.0 10.0\"/>";
		final PointMap old = CoordinateTransforms.toPointMap(CoordinateTransformSpec.ict("mpicbg.trakem2.transform.AffineModel2D",
			"2.0 0.0 0.0 1.0 20.0 10.0"));
		final TransformBoundingBox box0 = TransformBoundingBox.of(old, 100, 80, 16);
		assertEquals("(20, 10, 198, 79)", box0.toString());
		final String text = TrakEM2ProjectReaderTest.small(" ct_id=\"42\"", "\t\t\t\t" + oldCt + "\n")
			.replace("width=\"100.0\" height=\"80.0\" transform=\"matrix(1.0,0.0,0.0,1.0,10.5,-3.0)\"",
				"width=\"198.0\" height=\"79.0\" transform=\"matrix(1.0,0.0,0.0,1.0,30.5,7.0)\"");
		final Path in = dir.resolve("ct.xml");
		Files.write(in, text.getBytes(StandardCharsets.ISO_8859_1));
		final TrakEM2Project p = TrakEM2ProjectReader.read(in);
		final CoordinateTransformSpec shift = CoordinateTransformSpec.ict("mpicbg.trakem2.transform.TranslationModel2D", "-5.5 2.25");
		final Map<String, CoordinateTransformSpec> cts = new LinkedHashMap<>();
		cts.put("5", shift);
		cts.put("6", lens(64, 32));
		final Path out = dir.resolve("ct-corrected.xml");
		writeCorrected(p, cts, out);
		final String o = new String(Files.readAllBytes(out), StandardCharsets.ISO_8859_1);
		assertTrue(o.contains("\t\t\t\t<ict_transform_list>\n\t\t\t\t\t" + oldCt + "\n\t\t\t\t\t<ict_transform class=\"" +
			"mpicbg.trakem2.transform.TranslationModel2D\" data=\"-5.5 2.25\"/>\n\t\t\t\t</ict_transform_list>\n"), o);
		assertFalse(o.contains("ct_id"));
		final StringBuilder decls = new StringBuilder();
		for (final String d : TrakEM2Doctype.CT_DECLARATIONS) decls.append('\t').append(d).append('\n');
		assertTrue(o.contains("\t<!ELEMENT project (anything)>\n" + decls + "] >"), o);

		final TrakEM2Project q = TrakEM2ProjectReader.read(out);
		final TrakEM2Patch a = q.patch("5");
		assertNull(a.ctId);
		// combined box: x from 20 - 5.5 = 14.5 -> 14; y from 10 + 2.25 = 12.25 -> 12
		assertEquals(198.0, a.width);
		assertEquals(79.0, a.height);
		// AT0 = AT_xml * T(-20, -10) = (10.5, -3); then + (14, 12)
		assertArrayEquals(new double[] { 1, 0, 0, 1, 24.5, 9 }, a.affine());
		assertEquals(1, a.transforms.size());
		assertEquals(2, a.transforms.get(0).children.size());
		// the self-closing patch 6 (scale 2 affine) got children and an end tag
		final TrakEM2Patch b = q.patch("6");
		assertEquals(1, b.transforms.size());
		assertTrue(o.contains("mres=\"8\" width=\"63.0\" height=\"31.0\">\n\t\t\t\t<ict_transform class=\"lenscorrection.NonLinearTransform\""), o);
		assertTrue(o.contains("\"/>\n\t\t\t</t2_patch>\n\t\t</t2_layer>"), o);
		final TransformBoundingBox bb = TransformBoundingBox.of(CoordinateTransforms.toPointMap(b.transforms.get(0)), 64, 32, 8);
		assertArrayEquals(new double[] { 2, 0, 0, 2, 2 * bb.x, 2 * bb.y }, b.affine());

		// correcting the corrected copy appends to the list
		final Path twice = dir.resolve("twice.xml");
		final Map<String, CoordinateTransformSpec> again = new LinkedHashMap<>();
		again.put("5", shift);
		writeCorrected(q, again, twice);
		final TrakEM2Patch c = TrakEM2ProjectReader.read(twice).patch("5");
		assertEquals(3, c.transforms.get(0).children.size());
		// (x-box of [affine, shift, shift]: 20 - 11 = 9) AT0 = (24.5 - 14, 9 - 12) + (9, 14)
		assertArrayEquals(new double[] { 1, 0, 0, 1, 19.5, 11 }, c.affine());
	}

	@Test
	void refusesToOverwriteTheInputAlsoThroughALink() throws Exception {
		final Path in = dir.resolve("in.xml");
		Files.write(in, TrakEM2ProjectReaderTest.small("", "").getBytes(StandardCharsets.ISO_8859_1));
		final TrakEM2Project p = TrakEM2ProjectReader.read(in);
		final Map<String, CoordinateTransformSpec> cts = Collections.singletonMap("5", lens(100, 80));
		final byte[] before = Files.readAllBytes(in);
		assertThrows(OverlapLensException.class, () -> writeCorrected(p, cts, in));
		assertThrows(OverlapLensException.class, () -> writeCorrected(p, cts, dir.resolve("x/../in.xml")));
		final Path link = dir.resolve("link.xml");
		Files.createSymbolicLink(link, in);
		assertThrows(OverlapLensException.class, () -> writeCorrected(p, cts, link));
		assertArrayEquals(before, Files.readAllBytes(in));
		final OverlapLensException e = assertThrows(OverlapLensException.class,
			() -> writeCorrected(p, Collections.singletonMap("99", lens(100, 80)), dir.resolve("o.xml")));
		assertTrue(e.getMessage().contains("no patch with oid 99"));
	}

	@Test
	void keepsWindowsLineEndings() throws Exception {
		final Path in = dir.resolve("crlf.xml");
		final String text = TrakEM2ProjectReaderTest.small("", "").replace("\n", "\r\n");
		Files.write(in, text.getBytes(StandardCharsets.ISO_8859_1));
		final Path out = dir.resolve("crlf-out.xml");
		writeCorrected(TrakEM2ProjectReader.read(in), Collections.singletonMap("5", lens(100, 80)), out);
		final String o = new String(Files.readAllBytes(out), StandardCharsets.ISO_8859_1);
		assertEquals(o.split("\n", -1).length, o.split("\r\n", -1).length, "every line ends in CRLF");
		assertTrue(o.contains(">\r\n\t\t\t\t<ict_transform class=\"lenscorrection.NonLinearTransform\""), o);
		// lines that were not edited are all still there
		final List<String> outLines = Arrays.asList(o.split("\r\n", -1));
		for (final String line : text.split("\r\n", -1))
			if (!line.contains("<t2_patch oid=\"5\"") && !line.contains("<project ") && !line.equals("] >"))
				assertTrue(outLines.contains(line), line);
	}

	@Test
	void refusesPatchesWhoseCtLivesOnlyInTheCtFolder() throws Exception {
		// ct_id without an inline CT: the CT is in trakem2.<unuid>/trakem2.cts/, which a new unuid would orphan
		final Path in = dir.resolve("ctfile.xml");
		Files.write(in, TrakEM2ProjectReaderTest.small(" ct_id=\"42\"", "").getBytes(StandardCharsets.ISO_8859_1));
		final TrakEM2Project p = TrakEM2ProjectReader.read(in);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> writeCorrected(p,
			Collections.singletonMap("6", lens(64, 32)), dir.resolve("o.xml")));
		assertTrue(e.getMessage().contains("patch 5") && e.getMessage().contains("ct_id=42"), e.getMessage());
		// nothing to change: still a faithful copy
		writeCorrected(p, Collections.emptyMap(), dir.resolve("same.xml"));
		assertArrayEquals(Files.readAllBytes(in), Files.readAllBytes(dir.resolve("same.xml")));
	}

	@Test
	void writesGzipWhenAsked() throws Exception {
		final Path in = dir.resolve("in.xml");
		Files.write(in, TrakEM2ProjectReaderTest.small("", "").getBytes(StandardCharsets.ISO_8859_1));
		final Path out = dir.resolve("out.xml.gz");
		writeCorrected(TrakEM2ProjectReader.read(in), Collections.singletonMap("5", lens(100, 80)), out);
		final TrakEM2Project q = TrakEM2ProjectReader.read(out);
		assertTrue(q.gzipped);
		assertEquals(1, q.patch("5").transforms.size());
	}

	@Test
	void aProjectWrittenElsewhereStillFindsItsImages() throws Exception {
		final Path in = dir.resolve("p.xml");
		AtomicFiles.write(in, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "tiles/a.tif", 100,
			80, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "/abs/b.tif", 100, 80, 0, 0, 255, 90, 0))));
		final TrakEM2Project p = TrakEM2ProjectReader.read(in);
		final Path out = dir.resolve("elsewhere/deeper/corrected.xml");
		writeCorrected(p, Collections.singletonMap("5", lens(100, 80)), out);
		final TrakEM2Project q = TrakEM2ProjectReader.read(out);
		assertEquals(p.patches().get(0).imagePath, q.patches().get(0).imagePath, "relative path re-based");
		assertEquals(p.patches().get(1).imagePath, q.patches().get(1).imagePath, "absolute path kept");
		assertTrue(new String(Files.readAllBytes(out), StandardCharsets.ISO_8859_1).contains(
			"file_path=\"../../tiles/a.tif\""));
	}

	@Test
	void charactersTheEncodingLacksBecomeCharacterReferences() {
		final byte[] b = XmlText.encode("<a file_path=\"\u6f22\u5b57.tif\" title=\"caf\u00e9 \ud83d\ude00\"/>",
			StandardCharsets.ISO_8859_1);
		assertEquals("<a file_path=\"&#28450;&#23383;.tif\" title=\"caf\u00e9 &#128512;\"/>", new String(b,
			StandardCharsets.ISO_8859_1));
	}

	@Test
	void replaceSwapsTheLensCorrectionAndKeepsTheOtherTransformsInOrder() throws Exception {
		final Path in = dir.resolve("in.xml");
		Files.write(in, TrakEM2ProjectReaderTest.small("", "").getBytes(StandardCharsets.ISO_8859_1));
		final Path once = dir.resolve("once.xml");
		writeCorrected(TrakEM2ProjectReader.read(in), Collections.singletonMap("5", lens(100, 80)), once);
		// a second, non-lens transform after the lens correction
		final CoordinateTransformSpec shift = CoordinateTransformSpec.ict("mpicbg.trakem2.transform.TranslationModel2D",
			"3.0 4.0");
		final Path two = dir.resolve("two.xml");
		writeCorrected(TrakEM2ProjectReader.read(once), Collections.singletonMap("5", shift), two);
		final CoordinateTransformSpec other = lens(100, 80);
		final NonLinearTransform t = NonLinearTransformFit.fit(RadialDivisionModel.exact(100, 80, -2e-8, 40, 50), 100, 80,
			5).transform;
		final CoordinateTransformSpec newLens = CoordinateTransformSpec.ict(NonLinearTransform.CLASS_NAME, t.format());
		final Path swapped = dir.resolve("swapped.xml");
		writeCorrected(TrakEM2ProjectReader.read(two), Collections.singletonMap("5", newLens),
			swapped, true);
		final TrakEM2Patch p = TrakEM2ProjectReader.read(swapped).patch("5");
		final CoordinateTransformSpec list = p.transforms.get(0);
		assertEquals(2, list.children.size(), list.toString());
		assertEquals(newLens.data, list.children.get(0).data);
		assertEquals(shift.className, list.children.get(1).className);
		assertNotEquals(other.data, list.children.get(0).data);
		// the same box as writing [new lens, shift] onto the uncorrected patch directly
		final Path direct = dir.resolve("direct.xml");
		writeCorrected(TrakEM2ProjectReader.read(in), Collections.singletonMap("5",
			CoordinateTransformSpec.list(Arrays.asList(newLens, shift))), direct);
		final TrakEM2Patch d = TrakEM2ProjectReader.read(direct).patch("5");
		assertArrayEquals(d.affine(), p.affine(), 1e-9);
		assertEquals(d.width, p.width, 1e-9);
		assertEquals(d.height, p.height, 1e-9);
	}

	@Test
	void theMipmapsFolderResolvesBesideTheXml() throws Exception {
		final Path xml = dir.resolve("deep/c.xml");
		final List<Path> made = AtomicFiles.createMissingFolders(TrakEM2ProjectWriter.mipmapsDir(xml,
			"trakem2.1.2.3/trakem2.mipmaps/"), TrakEM2ProjectWriter.MIPMAPS_FOLDER);
		assertTrue(Files.isDirectory(dir.resolve("deep/trakem2.1.2.3/trakem2.mipmaps")));
		AtomicFiles.removeFolders(made);
		assertFalse(Files.exists(dir.resolve("deep")));
	}

	@Test
	void relinkedChangesOnlyTheImagePathsAndTheUnuid() throws Exception {
		final Path in = dir.resolve("p.xml");
		AtomicFiles.write(in, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "tiles/a.tif", 100,
			80, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "tiles/b.tif", 100, 80, 0, 0, 255, 90, 0))));
		final TrakEM2Project p = TrakEM2ProjectReader.read(in);
		final Path out = dir.resolve("undistorted").resolve("p.xml");
		writeRelinked(p, Collections.singletonMap("5", dir.resolve("undistorted").resolve("a.tif")),
			out);
		final TrakEM2Project q = TrakEM2ProjectReader.read(out);
		assertEquals(dir.resolve("undistorted").resolve("a.tif").toAbsolutePath(), q.patches().get(0).imagePath);
		assertEquals(p.patches().get(1).imagePath, q.patches().get(1).imagePath, "the other tile keeps its image");
		assertNotEquals(p.unuid, q.unuid);
		assertNotEquals(p.mipmapsFolder, q.mipmapsFolder);
		final String t = new String(Files.readAllBytes(out), StandardCharsets.ISO_8859_1);
		assertTrue(t.contains("file_path=\"a.tif\"") && t.contains("file_path=\"../tiles/b.tif\""), t);
		final String original = new String(Files.readAllBytes(in), StandardCharsets.ISO_8859_1);
		assertEquals(original.replace(p.unuid, q.unuid).replace("tiles/a.tif", "a.tif").replace("tiles/b.tif",
			"../tiles/b.tif"), t, "nothing else changes");
		assertThrows(OverlapLensException.class, () -> writeRelinked(p, Collections.emptyMap(), in));
	}
}
