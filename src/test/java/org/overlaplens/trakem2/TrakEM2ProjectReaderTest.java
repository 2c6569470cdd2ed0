package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Arrays;
import java.util.List;
import java.util.zip.GZIPOutputStream;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

class TrakEM2ProjectReaderTest {

	static final Path RHIZO = Paths.get("../shared/data/trakem2-xml/rhizoTrak_t23.xml");

	@TempDir
	Path dir;

	/** A small hand-written project: upper-case names, a CT list, a stack slice, an absolute path. */
	static String small(final String patchExtra, final String patchChildren) {
		return "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n" +
			"<!DOCTYPE trakem2_anything [\n\t<!ELEMENT trakem2 (project,t2_layer_set,t2_display)>\n" +
			"\t<!ELEMENT project (anything)>\n] >\n" +
			"<trakem2>\n<!-- a comment with <t2_patch> inside -->\n" +
			"\t<project id=\"0\" title=\"x\" unuid=\"1.2.3\" mipmaps_folder=\"trakem2.1.2.3/trakem2.mipmaps/\" storage_folder=\"\" mesh_resolution=\"16\">\n\t</project>\n" +
			"\t<T2_LAYER_SET oid=\"3\">\n" +
			"\t\t<t2_layer oid=\"4\" thickness=\"2.5\" z=\"7.0\">\n" +
			"\t\t\t<t2_patch oid=\"5\" width=\"100.0\" height=\"80.0\" transform=\"matrix(1.0,0.0,0.0,1.0,10.5,-3.0)\" title=\"a^#^b &amp; c\" " +
			"type=\"1\" file_path=\"img/s.tif-----#slice=3\" o_width=\"100\" o_height=\"80\" min=\"1.0\" max=\"4095.0\"" + patchExtra + ">\n" +
			patchChildren + "\t\t\t</t2_patch>\n" +
			"\t\t\t<t2_patch OID=\"6\" transform=\"matrix(2,0,0,2,0,0)\" file_path=\"/abs/b.tif\" O_WIDTH=\"64\" o_height=\"32\" mres=\"8\"/>\n" +
			"\t\t</t2_layer>\n\t\t<t2_layer oid=\"7\" thickness=\"1.0\" z=\"8.0\"/>\n" +
			"\t</T2_LAYER_SET>\n</trakem2>\n";
	}

	private Path write(final String name, final String text) throws Exception {
		final Path p = dir.resolve(name);
		Files.write(p, text.getBytes(StandardCharsets.ISO_8859_1));
		return p;
	}

	@Test
	void readsEverythingTheModelHolds() throws Exception {
		final Path f = write("s.xml", small(" ct_id=\"42\"",
			"\t\t\t\t<ict_transform_list>\n\t\t\t\t\t<ict_transform class=\"A\" data=\"1 2\"/>\n" +
				"\t\t\t\t\t<iict_transform_list><iict_transform class=\"B\" data=\"3\"/></iict_transform_list>\n" +
				"\t\t\t\t</ict_transform_list>\n"));
		final TrakEM2Project p = TrakEM2ProjectReader.read(f);
		assertEquals("1.2.3", p.unuid);
		assertEquals("trakem2.1.2.3/trakem2.mipmaps/", p.mipmapsFolder);
		assertEquals("", p.storageFolder);
		assertEquals(16, p.meshResolution);
		assertEquals(2, p.layers().size());
		assertEquals("4", p.layers().get(0).oid);
		assertEquals(7.0, p.layers().get(0).z);
		assertEquals(2.5, p.layers().get(0).thickness);
		assertEquals(0, p.layers().get(1).patches().size());
		final TrakEM2Patch a = p.layers().get(0).patches().get(0);
		assertEquals("5", a.oid);
		assertEquals("a\"b & c", a.title);
		assertEquals(dir.resolve("img/s.tif").toAbsolutePath(), a.imagePath);
		assertEquals(3, a.sliceIndex);
		assertEquals(100, a.oWidth);
		assertEquals(80, a.oHeight);
		assertArrayEquals(new double[] { 1, 0, 0, 1, 10.5, -3 }, a.affine());
		assertEquals(1, a.type);
		assertEquals(4095.0, a.max);
		assertEquals(16, a.mres); // from the project
		assertEquals("42", a.ctId);
		assertEquals(1, a.transforms.size());
		final CoordinateTransformSpec list = a.transforms.get(0);
		assertTrue(list.isList());
		assertEquals("A", list.children.get(0).className);
		assertEquals("1 2", list.children.get(0).data);
		assertEquals("iict_transform_list", list.children.get(1).element);
		assertEquals("B", list.children.get(1).children.get(0).className);
		final TrakEM2Patch b = p.layers().get(0).patches().get(1);
		assertEquals("6", b.oid);
		assertEquals(Paths.get("/abs/b.tif"), b.imagePath);
		assertEquals(-1, b.sliceIndex);
		assertEquals(64.0, b.width); // defaults to o_width
		assertEquals(8, b.mres);
		assertNull(b.ctId);
		assertTrue(b.transforms.isEmpty());
		assertEquals(b, p.patch("6"));
	}

	@Test
	void readsGzipAndUtf8() throws Exception {
		final String text = small("", "").replace("ISO-8859-1", "UTF-8").replace("title=\"x\"", "title=\"\u00e9\u4e2d\"");
		final Path gz = dir.resolve("s.xml.gz");
		try (OutputStream o = new GZIPOutputStream(Files.newOutputStream(gz))) {
			o.write(text.getBytes(StandardCharsets.UTF_8));
		}
		final TrakEM2Project p = TrakEM2ProjectReader.read(gz);
		assertEquals(2, p.patches().size());
		assertEquals(StandardCharsets.UTF_8, p.charset);
		assertTrue(p.gzipped);
	}

	@Test
	void readsUtf8WithByteOrderMark() throws Exception {
		final Path f = dir.resolve("bom.xml");
		final byte[] body = small("", "").replace("ISO-8859-1", "UTF-8").getBytes(StandardCharsets.UTF_8);
		final byte[] bytes = new byte[body.length + 3];
		bytes[0] = (byte) 0xef;
		bytes[1] = (byte) 0xbb;
		bytes[2] = (byte) 0xbf;
		System.arraycopy(body, 0, bytes, 3, body.length);
		Files.write(f, bytes);
		assertEquals(2, TrakEM2ProjectReader.read(f).patches().size());
	}

	@Test
	void readsWhatTheCreatorWrites() throws Exception {
		final List<TrakEM2ProjectCreator.NewPatch> tiles = Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("t \"0\"", "tiles/t0.tif", 512, 384, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("t1", "t1.tif", 500, 300, 1, 12.5, 4000, 460.25, -3));
		final Path f = dir.resolve("c.xml");
		AtomicFiles.write(f, TrakEM2ProjectCreator.encode("montage", tiles));
		final TrakEM2Project p = TrakEM2ProjectReader.read(f);
		assertEquals(1, p.layers().size());
		assertEquals(Unuid.mipmapsFolder(p.unuid), p.mipmapsFolder);
		assertEquals(2, p.patches().size());
		for (int i = 0; i < 2; i++) {
			final TrakEM2ProjectCreator.NewPatch n = tiles.get(i);
			final TrakEM2Patch r = p.patches().get(i);
			assertEquals(n.title, r.title);
			assertEquals(dir.resolve(n.relativeFilePath).toAbsolutePath(), r.imagePath);
			assertEquals(n.width, r.oWidth);
			assertEquals(n.height, r.oHeight);
			assertEquals(n.width, r.width);
			assertEquals(n.height, r.height);
			assertEquals(n.type, r.type);
			assertEquals(n.min, r.min);
			assertEquals(n.max, r.max);
			assertArrayEquals(new double[] { 1, 0, 0, 1, n.tx, n.ty }, r.affine());
			assertEquals(32, r.mres);
			assertTrue(r.transforms.isEmpty());
		}
		assertEquals("5", p.patches().get(0).oid);
		assertEquals("6", p.patches().get(1).oid);
	}

	@Test
	void readsTheRealRhizoTrakProject() {
		Assumptions.assumeTrue(Files.isRegularFile(RHIZO), "../shared/data absent: skipping the real project");
		final TrakEM2Project p = TrakEM2ProjectReader.read(RHIZO);
		assertEquals("1535470072952.1769088566.105536570", p.unuid);
		assertEquals(5, p.layers().size());
		assertEquals(5, p.patches().size());
		final TrakEM2Patch first = p.patches().get(0);
		assertEquals("19", first.oid);
		assertEquals(1420, first.oWidth);
		assertEquals(710, first.oHeight);
		assertEquals(4, first.type);
		assertEquals(4.0, p.layers().get(4).z);
	}

	private void assertFails(final String text, final String... expected) throws Exception {
		final Path f = write("bad.xml", text);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TrakEM2ProjectReader.read(f));
		for (final String s : expected) assertTrue(e.getMessage().contains(s), e.getMessage());
		assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
		assertTrue(!e.getMessage().contains("\n"), "one line");
	}

	@Test
	void malformedInputsNameFileLineAndProblem() throws Exception {
		final String good = small("", "");
		assertFails(good.replace("matrix(1.0,0.0,0.0,1.0,10.5,-3.0)", "matrix(1.0,0.0,0.0,10.5,-3.0)"),
			":12:", "transform", "six numbers");
		assertFails(good.replace("o_width=\"100\" ", ""), ":12:", "no o_width");
		assertFails(good.replace("O_WIDTH=\"64\"", "O_WIDTH=\"wide\""), ":14:", "not a number");
		assertFails(good.replaceAll("(?s)<!DOCTYPE.*?\\] >\n", ""), ":1:", "DOCTYPE");
		assertFails(good.replace("T2_LAYER_SET", "t2_something"), "no <t2_layer_set>");
		assertFails(good.substring(0, good.length() / 2), "malformed XML", "truncated");
		assertFails(good.replace("<t2_layer oid=\"7\"", "\u0000\u0001\u0002<t2_layer oid=\"7\""), ":16:", "malformed XML");
		final Path gz = write("bad.xml.gz", good);
		assertTrue(assertThrows(OverlapLensException.class, () -> TrakEM2ProjectReader.read(gz)).getMessage()
			.contains("not gzip"));
		final byte[] zipped;
		try (java.io.ByteArrayOutputStream bo = new java.io.ByteArrayOutputStream();
			OutputStream o = new GZIPOutputStream(bo))
		{
			o.write(good.getBytes(StandardCharsets.ISO_8859_1));
			o.close();
			zipped = bo.toByteArray();
		}
		final Path cut = dir.resolve("cut.xml.gz");
		Files.write(cut, Arrays.copyOf(zipped, zipped.length / 2));
		assertTrue(assertThrows(OverlapLensException.class, () -> TrakEM2ProjectReader.read(cut)).getMessage()
			.contains("truncated"));
		final Path missing = dir.resolve("nope.xml");
		assertTrue(assertThrows(OverlapLensException.class, () -> TrakEM2ProjectReader.read(missing)).getMessage()
			.contains("no such file"));
	}

	@Test
	void externalEntitiesAreNotLoaded() throws Exception {
		final Path secret = write("secret.txt", "SECRET");
		final String text = small("", "").replace("\t<!ELEMENT project (anything)>\n",
			"\t<!ELEMENT project (anything)>\n\t<!ENTITY x SYSTEM \"" + secret.toUri() + "\">\n")
			.replace("title=\"x\"", "title=\"&x;\"");
		final Path f = write("xxe.xml", text);
		// either refused or read without the file's content; never the secret
		try {
			final TrakEM2Project p = TrakEM2ProjectReader.read(f);
			assertTrue(!p.text.isEmpty());
		}
		catch (final OverlapLensException e) {
			assertTrue(!e.getMessage().contains("SECRET"));
		}
	}
}
