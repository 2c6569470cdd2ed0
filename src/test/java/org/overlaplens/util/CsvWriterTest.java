package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

class CsvWriterTest {

	@Test
	void headerThenRowsEachEndingInANewline(@TempDir final Path dir) throws Exception {
		final Path f = dir.resolve("t.csv");
		AtomicFiles.write(f, CsvWriter.encode("a,b,c,d", csv -> {
			csv.add("").add(0.1).add(7).add(true).endRow();
			csv.add("x").add(1e-9).add(-3L).add(false).endRow();
		}));
		assertEquals("a,b,c,d\n,0.1,7,true\nx,1.0E-9,-3,false\n", new String(Files.readAllBytes(f),
			StandardCharsets.UTF_8));
	}

	@Test
	void aFailingRowLeavesNoFile(@TempDir final Path dir) {
		final Path f = dir.resolve("t.csv");
		assertThrows(OverlapLensException.class, () -> AtomicFiles.write(f, CsvWriter.encode("a", csv -> {
			csv.add(1).endRow();
			throw new IOException("disk full");
		})));
		assertFalse(Files.exists(f));
	}
}
