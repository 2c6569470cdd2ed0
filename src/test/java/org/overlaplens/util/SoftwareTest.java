package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Paths;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;

class SoftwareTest {

	/** Maven filtered software.properties before the tests ran: the version is the pom's, never a placeholder. */
	@Test
	void theRunningBuildHasThePomsVersionAndACommitOrUnknown() throws Exception {
		final String pom = new String(Files.readAllBytes(Paths.get("pom.xml")), StandardCharsets.UTF_8);
		final Matcher m = Pattern.compile("<artifactId>Overlap_Lens</artifactId>\\s*<version>([^<]+)</version>")
			.matcher(pom);
		assertTrue(m.find(), "the pom's own version");
		final Software s = Software.running();
		assertEquals("OverlapLens", s.name);
		assertEquals(m.group(1), s.version);
		assertTrue(s.commit.matches("[0-9a-f]{40}") || s.commit.equals(Software.UNKNOWN), s.commit);
		assertEquals("OverlapLens " + s.version + " (commit " + s.commit + ")", s.describe());
		assertEquals(java.util.Arrays.asList("name", "version", "commit"), new java.util.ArrayList<>(s.toJson().keySet()));
		assertEquals(s.commit, s.toJson().get("commit"));
	}

	/** A class path Maven did not filter (an IDE), a build without git, or no resource at all: "unknown". */
	@Test
	void unfilteredOrMissingValuesReadAsUnknown() {
		assertEquals(Software.UNKNOWN, Software.value("${project.version}"));
		assertEquals(Software.UNKNOWN, Software.value(" "));
		assertEquals(Software.UNKNOWN, Software.value(null));
		assertEquals("0.2.0", Software.value(" 0.2.0 "));
		assertEquals(Software.UNKNOWN, Software.commit("${buildNumber}"));
		assertEquals(Software.UNKNOWN, Software.commit("UNKNOWN"));
		assertEquals("b79647de1e46240cd200fffa14ae69e514f24725", Software.commit("B79647DE1E46240CD200FFFA14AE69E514F24725"));
		final Software none = Software.read("no-such.properties");
		assertEquals(Software.UNKNOWN, none.commit);
		// the test class path has no jar manifest either
		assertEquals(Software.UNKNOWN, none.version);
	}
}
