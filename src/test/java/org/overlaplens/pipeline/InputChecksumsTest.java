package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Collections;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

class InputChecksumsTest {

	@TempDir
	Path dir;

	@Test
	void backgroundAndInlineDigestsAreTheFilesSha256() throws Exception {
		final Path a = dir.resolve("a.bin"), b = dir.resolve("b.bin");
		final byte[] big = new byte[300_000];
		for (int i = 0; i < big.length; i++) big[i] = (byte) (i * 31 + (i >> 9));
		Files.write(a, big);
		Files.write(b, "abc".getBytes("US-ASCII"));
		for (final boolean background : new boolean[] { true, false }) {
			try (InputChecksums c = new InputChecksums(Arrays.asList(a, b, a), background)) {
				// the published SHA-256 of "abc"
				assertEquals("ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad", c.get(b));
				assertEquals(Checksums.sha256(a), c.get(a));
				assertTrue(c.seconds() >= 0);
			}
		}
	}

	@Test
	void aDigestComputedElsewhereIsTakenAsItIsAndTheFileIsNotRead() {
		// a file that is not there: reading it would fail, so the digest can only come from known()
		final Path remote = dir.resolve("on-an-executor.tif");
		try (InputChecksums c = new InputChecksums(Collections.singletonList(remote), false)) {
			c.known(remote, "00ff");
			assertEquals("00ff", c.get(remote));
			assertEquals(0, c.seconds());
		}
	}

	@Test
	void aMissingFileFailsWithItsName() {
		final Path gone = dir.resolve("gone.tif");
		for (final boolean background : new boolean[] { true, false }) {
			try (InputChecksums c = new InputChecksums(Collections.singletonList(gone), background)) {
				final OverlapLensException e = assertThrows(OverlapLensException.class, () -> c.get(gone));
				assertTrue(e.getMessage().contains("gone.tif"), e.getMessage());
			}
		}
	}
}
