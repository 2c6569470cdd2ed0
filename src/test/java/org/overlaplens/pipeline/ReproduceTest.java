package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Arrays;
import java.util.Collections;

import org.junit.jupiter.api.Test;

/** report.html's Reproduce line (issue 16): absolute paths, the jar that exists, Fiji lines pasteable as is. */
class ReproduceTest {

	@Test
	void aFijiMacroLineIsGivenAsItIsWithoutShellQuotes() {
		final String macro = "run(\"Estimate Lens Distortion...\", \"project=[/data/my project.xml] outputdir=[/tmp/o] " +
			"norm=200\");";
		final Reproduce r = Reproduce.of(Collections.singletonList(macro));
		assertEquals(macro, r.line);
		assertTrue(r.how.contains("macro editor"));
	}

	@Test
	void pathsThatExistAreMadeAbsoluteAndTheRestIsQuotedForAShell() {
		// pom.xml exists in the folder the tests run in; the output folder need not
		final Reproduce r = Reproduce.of(Arrays.asList("java", "-jar", "overlap-lens.jar", "estimate", "pom.xml",
			"--out=src", "--tiles", "0,1,2,3", "--layer", "my layer"));
		final String pom = Paths.get("pom.xml").toAbsolutePath().toString(), src = Paths.get("src").toAbsolutePath()
			.toString();
		assertTrue(r.line.contains(" estimate " + pom + " --out=" + src + " --tiles 0,1,2,3 --layer 'my layer'"), r.line);
		assertEquals("relative/not-here", Reproduce.absolute("relative/not-here"), "a path that does not exist stays");
		assertEquals("--threads", Reproduce.absolute("--threads"));
		assertEquals("'it'\\''s'", Reproduce.quote("it's"));
	}

	@Test
	void theJarIsTheOneThatExists() {
		final Reproduce r = Reproduce.of(Arrays.asList("java", "-jar", "overlap-lens.jar", "--version"));
		final Path jar = Reproduce.runningJar();
		// in the build: target/classes, with target/overlap-lens.jar beside it once packaged
		final Path built = Paths.get("target", "overlap-lens.jar").toAbsolutePath();
		if (Files.isRegularFile(built)) assertEquals(built, jar);
		if (jar != null) {
			assertTrue(r.line.startsWith("java -jar " + jar + " "), r.line);
			assertFalse(r.how.contains("mvn package"));
		}
		else {
			assertTrue(r.line.startsWith("java -jar overlap-lens.jar "), r.line);
			assertTrue(r.how.contains("mvn package"), "says where the jar comes from");
		}
	}
}
