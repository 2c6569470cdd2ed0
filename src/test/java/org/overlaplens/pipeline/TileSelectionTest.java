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

class TileSelectionTest {

	@TempDir
	Path dir;

	/** A project whose one layer sits at the given z (as text). */
	private TrakEM2Project atZ(final String... zs) throws Exception {
		final Path p = dir.resolve("p.xml");
		TrakEM2ProjectCreator.write(p, "p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 100, 80, 0,
			0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 100, 80, 0, 0, 255, 90, 0)));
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
}
