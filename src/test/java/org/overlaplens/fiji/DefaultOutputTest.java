package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class DefaultOutputTest {

	@Test
	void anEmptyPathIsUnset() {
		org.junit.jupiter.api.Assertions.assertTrue(DefaultOutput.unset(null));
		org.junit.jupiter.api.Assertions.assertTrue(DefaultOutput.unset(new File("")));
		org.junit.jupiter.api.Assertions.assertTrue(DefaultOutput.unset(new File(" ")));
		org.junit.jupiter.api.Assertions.assertFalse(DefaultOutput.unset(new File("out")));
	}

	@Test
	void besideTheProjectNamedAfterItNeverOverAnExistingOne(@TempDir final Path dir) throws Exception {
		final File project = dir.resolve("run.7.xml").toFile();
		assertEquals(dir.resolve("run.7-lens").toFile(), DefaultOutput.besideProject(project, "-lens", ""));
		Files.createDirectory(dir.resolve("run.7-lens"));
		assertEquals(dir.resolve("run.7-lens-2").toFile(), DefaultOutput.besideProject(project, "-lens", ""));
		Files.write(dir.resolve("run.7-lens-2"), new byte[0]); // a file of that name counts too
		assertEquals(dir.resolve("run.7-lens-3").toFile(), DefaultOutput.besideProject(project, "-lens", ""));
		assertEquals(dir.resolve("run.7-corrected.xml").toFile(), DefaultOutput.besideProject(project, "-corrected",
			".xml"));
		Files.write(dir.resolve("run.7-corrected.xml"), new byte[0]);
		assertEquals(dir.resolve("run.7-corrected-2.xml").toFile(), DefaultOutput.besideProject(project, "-corrected",
			".xml"));
	}
}
