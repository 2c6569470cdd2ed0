package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.match.Rect;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

class TileFeaturesTest {

	@Test
	void overlappingRegionsGiveEachKeypointOnce(@TempDir final Path dir) {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir;
		s.tile = 512;
		s.columns = 1;
		s.rows = 1;
		final TrakEM2Patch patch = TrakEM2ProjectReader.read(SynthPipeline.run(s).project).patches().get(0);
		// a tall and a wide strip sharing the corner [0,160) x [0,160), like T0's strips of a 2x2 block
		final List<Rect> strips = Arrays.asList(new Rect(0, 0, 160, 512), new Rect(0, 0, 512, 160));
		final List<Feature> both = TileFeatures.extract(patch, strips, new SiftParameters(), 2);
		final List<Feature> tall = TileFeatures.extract(patch, strips.subList(0, 1), new SiftParameters(), 2);
		int inCorner = 0;
		for (int i = 0; i < both.size(); i++) {
			final Feature f = both.get(i);
			if (f.x < 150 && f.y < 150) inCorner++;
			if (f.x >= 160 || f.y >= 160) continue;
			for (int j = i + 1; j < both.size(); j++) {
				final Feature g = both.get(j);
				if (g.x >= 160 || g.y >= 160) continue;
				// the same keypoint found again by the wide strip
				final boolean close = Math.abs(f.x - g.x) < 0.5 && Math.abs(f.y - g.y) < 0.5 && Math.abs(f.scale / g.scale - 1) <
					0.05;
				assertTrue(!close, "keypoint " + f.x + "," + f.y + " twice");
			}
		}
		assertTrue(inCorner > 20, "the corner has features: " + inCorner);
		int tallCorner = 0;
		for (final Feature f : tall) if (f.x < 150 && f.y < 150) tallCorner++;
		assertEquals(tallCorner, inCorner, "the corner's keypoints are the tall strip's, once");
		final Region wide = new Region(0, 0, 512, 160);
		assertTrue(both.stream().anyMatch(f -> f.x > 200 && wide.containsPoint(f.x, f.y)), "and the wide strip's own");
	}
}
