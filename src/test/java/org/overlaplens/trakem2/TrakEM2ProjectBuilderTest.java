package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Collections;

import org.junit.jupiter.api.Test;

class TrakEM2ProjectBuilderTest {

	@Test
	void buildsLayersOfPatchesTheReaderReadsBack() {
		final TrakEM2ProjectBuilder b = new TrakEM2ProjectBuilder();
		b.layer(0.5).add(new TrakEM2ProjectBuilder.Patch("tile \"a\"", Paths.get("/d/a.tif"), 64, 48, new double[] { 1, 0,
			0, 1, 3, 4 }, 0, 255, Collections.emptyList()));
		b.layer(2).add(new TrakEM2ProjectBuilder.Patch("b", Paths.get("/d/b.tif"), 64, 48, new double[] { 0.9, 0.1, -0.1,
			0.9, 40, 0 }, Double.NaN, Double.NaN, Collections.singletonList(CoordinateTransformSpec.ict(
				"mpicbg.trakem2.transform.TranslationModel2D", "1 2"))));
		final Path f = Paths.get("/d/specs.json");
		final TrakEM2Project p = b.build(f, "specs.json");
		assertEquals(f, p.file);
		assertEquals(2, p.layers().size());
		assertEquals(0.5, p.layers().get(0).z);
		final TrakEM2Patch a = p.layers().get(0).patches().get(0), c = p.layers().get(1).patches().get(0);
		assertEquals("5", a.oid);
		assertEquals("6", c.oid);
		assertEquals("tile \"a\"", a.title);
		assertEquals(Paths.get("/d/a.tif"), a.imagePath);
		assertEquals(255, a.max);
		assertTrue(Double.isNaN(c.max));
		assertArrayEquals(new double[] { 0.9, 0.1, -0.1, 0.9, 40, 0 }, c.affine(), 0);
		assertEquals("1 2", c.transforms.get(0).data);
		assertTrue(p.unuid != null && p.mipmapsFolder.startsWith("trakem2."), p.mipmapsFolder);
	}
}
