package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

/** The independently written project must read back through the project's reader exactly as written. */
class ProjectXmlTest {

	@TempDir
	Path dir;

	@Test
	void readsBackWithOffsetsSizesTypesAndRanges() throws Exception {
		final List<ProjectXml.Patch> patches = Arrays.asList(
			new ProjectXml.Patch("101", "a \"quoted\" & <odd> title", "img_000.tif", 300, 200, 0, 0, 255, -123.456789012345, 0.1),
			new ProjectXml.Patch("108", "b", "sub/img_001.tif", 300, 200, 1, 2000, 60000, 251.00000000000003, 1e-7));
		final Path xml = dir.resolve("project.xml");
		ProjectXml.write(xml, "test", patches);
		final List<TrakEM2Patch> read = TrakEM2ProjectReader.read(xml).patches();
		assertEquals(2, read.size());
		for (int i = 0; i < 2; i++) {
			final ProjectXml.Patch want = patches.get(i);
			final TrakEM2Patch got = read.get(i);
			assertEquals(want.oid, got.oid);
			assertEquals(want.title, got.title);
			assertEquals(dir.resolve(want.file).normalize(), got.imagePath.normalize());
			final double[] a = got.affine();
			assertEquals(want.tx, a[4], 0, "x offset exactly as written");
			assertEquals(want.ty, a[5], 0, "y offset exactly as written");
			assertEquals(want.type, got.type);
			assertEquals(want.min, got.min, 0);
			assertEquals(want.max, got.max, 0);
			assertTrue(got.transforms.isEmpty());
		}
	}

	@Test
	void numbersAreWrittenPlainAndExact() {
		assertEquals("251", ProjectXml.num(251));
		assertEquals(-1e-7, Double.parseDouble(ProjectXml.num(-1e-7)), 0);
		assertTrue(!ProjectXml.num(-1e-7).contains("E"), "no exponent");
		assertEquals(0.1 + 0.2, Double.parseDouble(ProjectXml.num(0.1 + 0.2)), 0);
	}
}
