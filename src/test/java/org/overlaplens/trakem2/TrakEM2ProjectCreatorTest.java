package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import javax.xml.parsers.SAXParserFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.xml.sax.Attributes;
import org.xml.sax.helpers.DefaultHandler;
import org.overlaplens.util.AtomicFiles;

class TrakEM2ProjectCreatorTest {

	@TempDir
	Path dir;

	private static List<TrakEM2ProjectCreator.NewPatch> tiles() {
		return Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("tile \"0\" & co", "tiles/t0.tif", 512, 384, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("tile 1", "tiles/t1.tif", 512, 384, 1, 12.5, 4000, 460.25, -3));
	}

	@Test
	void wellFormedIso88591WithDoctypeTrakEM2Needs() throws Exception {
		final Path xml = dir.resolve("p.xml");
		AtomicFiles.write(xml, TrakEM2ProjectCreator.encode("montage", tiles()));
		final String text = new String(Files.readAllBytes(xml), StandardCharsets.ISO_8859_1);
		assertTrue(text.startsWith("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<!DOCTYPE trakem2_anything ["));
		final String subset = text.substring(text.indexOf('[') + 1, text.indexOf(']'));
		// TrakEM2 needs exactly one project declaration in the subset, and the CT declarations.
		assertEquals(1, subset.split("<!ELEMENT project ", -1).length - 1);
		assertTrue(TrakEM2Doctype.missingCtDeclarations(subset).isEmpty());
		for (final String a : new String[] { "oid", "title", "file_path", "o_width", "o_height", "width", "height",
			"type", "min", "max", "transform", "mres" })
			assertTrue(subset.contains("<!ATTLIST t2_patch " + a + " "), a);
		final int[] patches = { 0 };
		final String[] names = new String[8];
		SAXParserFactory.newInstance().newSAXParser().parse(xml.toFile(), new DefaultHandler() {
			@Override
			public void startElement(final String uri, final String local, final String q, final Attributes at) {
				if (q.equals("t2_patch")) names[patches[0]++] = at.getValue("title");
			}
		});
		assertEquals(2, patches[0]);
		// the stored title uses TrakEM2's ^#^ for the quote
		assertEquals("tile ^#^0^#^ & co", names[0]);
	}

	@Test
	void sameInputSameBytes() throws Exception {
		final Path a = dir.resolve("a.xml"), b = dir.resolve("b.xml");
		AtomicFiles.write(a, TrakEM2ProjectCreator.encode("m", tiles()));
		AtomicFiles.write(b, TrakEM2ProjectCreator.encode("m", tiles()));
		assertTrue(Arrays.equals(Files.readAllBytes(a), Files.readAllBytes(b)));
	}
}
