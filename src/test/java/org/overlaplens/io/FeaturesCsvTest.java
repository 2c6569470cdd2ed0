package org.overlaplens.io;

import org.overlaplens.sift.Feature;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

class FeaturesCsvTest {

	@TempDir
	Path dir;

	@Test
	void roundTripsFeaturesExactly() throws Exception {
		final byte[] d1 = new byte[128], d2 = new byte[128];
		for (int i = 0; i < 128; i++) {
			d1[i] = (byte) (2 * i);
			d2[i] = (byte) (255 - i);
		}
		final List<Feature> in = Arrays.asList(new Feature(1.25, -0.5, 1.7999999, 3.0e-3, d1),
			new Feature(1000.1234567891, 2.0, 12.5, -Math.PI, d2));
		final Path f = dir.resolve("f.csv");
		AtomicFiles.write(f, FeaturesCsv.encode(in));
		final List<String> lines = Files.readAllLines(f, StandardCharsets.UTF_8);
		assertEquals(3, lines.size());
		assertTrue(lines.get(0).startsWith("x,y,scale,orientation,d0,d1,"));
		assertTrue(lines.get(0).endsWith(",d127"));
		assertTrue(lines.get(1).endsWith(",254"), "descriptor bytes are unsigned");
		final List<Feature> out = FeaturesCsv.read(f);
		assertEquals(2, out.size());
		for (int i = 0; i < 2; i++) {
			assertEquals(in.get(i).x, out.get(i).x);
			assertEquals(in.get(i).y, out.get(i).y);
			assertEquals(in.get(i).scale, out.get(i).scale);
			assertEquals(in.get(i).orientation, out.get(i).orientation);
			assertArrayEquals(in.get(i).descriptor, out.get(i).descriptor);
		}
	}

	@Test
	void refusesMalformedFilesWithTheLine() throws Exception {
		final Path f = dir.resolve("bad.csv");
		Files.write(f, "x,y,z\n1,2,3\n".getBytes(StandardCharsets.UTF_8));
		assertThrows(OverlapLensException.class, () -> FeaturesCsv.read(f));
		Files.write(f, (FeaturesCsv.header(2) + "\n1,2,3,0,4,300\n").getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> FeaturesCsv.read(f));
		assertTrue(e.getMessage().contains(":2:"), e.getMessage());
	}
}
