package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Arrays;
import java.util.Collections;

import org.junit.jupiter.api.Test;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;

/** What the pipeline hands the report: each patch with its one name. */
class EstimateRunTest {

	@Test
	void tilesAreNamedByOidAndUnknownOidsStayAsTheyAre(@org.junit.jupiter.api.io.TempDir final Path dir) {
		final Path xml = dir.resolve("p.xml");
		AtomicFiles.write(xml, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a",
			"a.tif", 100, 80, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 100, 80, 0, 0, 255, 90,
				0))));
		final TrakEM2Project p = TrakEM2ProjectReader.read(xml);
		final EstimateRun run = new EstimateRun(p, p.patches(), Arrays.asList("a (oid 5)", "b (oid 6)"), null,
			Collections.<String, Object> emptyMap(), EstimateRun.Analyses.none("no 4-way overlap"), null, null, null);
		assertEquals("b (oid 6)", run.nameOf(p.patches().get(1).oid));
		assertEquals("99", run.nameOf("99"));
		assertNull(run.analyses.patches);
		assertEquals("no 4-way overlap", run.analyses.note);
		assertEquals(Paths.get("p.xml"), p.file.getFileName());
	}
}
