package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

/**
 * Issue 8's hardened parsing: no external DTD or entity is ever read (a project is data, not a pointer
 * to other files), the internal DTD and its entities still work, and a {@code pps} preprocessor script is
 * just an attribute.
 */
class TrakEM2ProjectReaderSecurityTest {

	@TempDir
	Path dir;

	private static String project(final String doctypeExtra, final String subsetExtra, final String layerSetBody,
		final String patchExtra)
	{
		return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE trakem2_anything " + doctypeExtra + "[\n" +
			"\t<!ELEMENT trakem2 (project,t2_layer_set)>\n\t<!ELEMENT project (anything)>\n" + subsetExtra + "] >\n" +
			"<trakem2>\n\t<project id=\"0\" title=\"p\" unuid=\"1.2.3\" mipmaps_folder=\"m/\" storage_folder=\"\">" +
			"</project>\n\t<t2_layer_set oid=\"3\">\n" + layerSetBody + "\t\t<t2_layer oid=\"4\" thickness=\"1.0\" " +
			"z=\"0.0\">\n\t\t\t<t2_patch oid=\"5\" width=\"64.0\" height=\"48.0\" transform=\"matrix(1.0,0.0,0.0,1.0,0.0," +
			"0.0)\" title=\"&who;\" type=\"0\" file_path=\"a.tif\" o_width=\"64\" o_height=\"48\" " + patchExtra +
			"></t2_patch>\n\t\t</t2_layer>\n\t</t2_layer_set>\n</trakem2>\n";
	}

	private Path write(final String name, final String text) throws IOException {
		final Path p = dir.resolve(name);
		Files.write(p, text.getBytes(StandardCharsets.UTF_8));
		return p;
	}

	@Test
	void internalEntitiesWork() throws IOException {
		final TrakEM2Project p = TrakEM2ProjectReader.read(write("p.xml", project("", "\t<!ENTITY who \"tester\">\n",
			"", "")));
		assertEquals("tester", p.patches().get(0).title);
	}

	@Test
	void externalDtdAndEntitiesAreNotRead() throws IOException {
		// if either file were read, the project would change (a second layer) or fail (a broken DTD)
		final Path dtd = write("evil.dtd", "<!ENTITY who \"from the external DTD\"> <!ELEMENT broken");
		final Path markup = write("layer.txt", "<t2_layer oid=\"99\" thickness=\"1.0\" z=\"42.0\"></t2_layer>");
		final Path secret = write("secret.txt", "SECRET");
		final String subset = "\t<!ENTITY who \"tester\">\n\t<!ENTITY layer SYSTEM \"" + markup.toUri() + "\">\n" +
			"\t<!ENTITY secret SYSTEM \"" + secret.toUri() + "\">\n";
		final Path file = write("x.xml", project("SYSTEM \"" + dtd.toUri() + "\" ", subset, "\t\t&layer;&secret;\n",
			""));
		// read, the DTD fails to parse and the entity's markup makes the file one OverlapLens refuses to edit
		final TrakEM2Project p = TrakEM2ProjectReader.read(file);
		assertEquals(1, p.layers().size(), "the external entity's markup was not read");
		assertEquals("tester", p.patches().get(0).title);
		assertFalse(p.text.contains("SECRET"));
	}

	@Test
	void parameterEntitiesAreRefusedInOneLine() throws IOException {
		final Path dtd = write("evil.dtd", "<!ENTITY who \"from the external DTD\">");
		final Path remote = write("remote.xml", project("", "\t<!ENTITY % remote SYSTEM \"" + dtd.toUri() +
			"\">\n\t%remote;\n", "", ""));
		assertRefused(remote, "parameter entity (%remote;)");
		// the JDK's parser prints a stack trace for this one; we refuse it before
		final Path bad = write("bad.xml", "<!DOCTYPE t [ <!ENTITY % p \"<!ENTITY x 'abc\"> %p; ]><t/>");
		assertRefused(bad, "parameter entity (%p;)");
		// found by fuzzing: the file ends inside an entity value of the DTD
		final Path cut = write("cut.xml", "<?xml version=\"1.0\"?>\n<!DOCTYPE trakem2_anything [\n\t<!ENTITY who " +
			"\"tester>\n</trakem2>\n");
		assertRefused(cut, "malformed XML");
	}

	private static void assertRefused(final Path file, final String message) {
		final PrintStream err = System.err;
		final ByteArrayOutputStream captured = new ByteArrayOutputStream();
		System.setErr(new PrintStream(captured, true));
		try {
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TrakEM2ProjectReader.read(file));
			assertTrue(e.getMessage().startsWith(file + ":") && e.getMessage().contains(message), e.getMessage());
		}
		finally {
			System.setErr(err);
		}
		assertEquals("", captured.toString(), "nothing printed to stderr");
	}

	@Test
	void aPreprocessorScriptIsOnlyAnAttribute() throws IOException {
		final Path script = write("script.bsh", "new java.io.File(\"" + dir.resolve("ran") + "\").createNewFile();");
		final TrakEM2Project p = TrakEM2ProjectReader.read(write("pps.xml", project("", "\t<!ENTITY who \"t\">\n", "",
			"pps=\"" + script.getFileName() + "\"")));
		assertEquals(1, p.patches().size());
		assertFalse(Files.exists(dir.resolve("ran")), "the pps script ran");
		assertTrue(Files.exists(script));
	}
}
