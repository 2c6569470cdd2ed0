package org.overlaplens.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

import ij.ImagePlus;
import ij.ImageStack;
import ij.io.FileSaver;
import ij.process.ByteProcessor;

/** Found by FeaturesPipelineFuzzTest: these TIFFs made ImageJ's decoder (and so {@code features}) hang. */
class TiffIfdChainTest {

	@TempDir
	Path dir;

	/** A valid 8-bit ImageJ TIFF (big-endian), its bytes. */
	private byte[] tiff(final int slices) throws IOException {
		final ImageStack st = new ImageStack(24, 20);
		for (int s = 0; s < slices; s++) {
			final ByteProcessor bp = new ByteProcessor(24, 20);
			for (int i = 0; i < 24 * 20; i++) bp.set(i, (i * 7 + s * 31) & 0xff);
			st.addSlice(bp);
		}
		final Path f = dir.resolve("valid" + slices + ".tif");
		final ImagePlus imp = new ImagePlus("t", st);
		assertTrue(slices == 1 ? new FileSaver(imp).saveAsTiff(f.toString()) : new FileSaver(imp).saveAsTiffStack(f
			.toString()));
		return Files.readAllBytes(f);
	}

	/** The file's bytes in its byte order ("II" little-endian, as ImageJ writes, or "MM"). */
	private static ByteBuffer buffer(final byte[] b) {
		return ByteBuffer.wrap(b).order(b[0] == 'I' ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN);
	}

	/** Byte position of the first IFD's next-IFD offset. */
	private static int nextLink(final byte[] b) {
		final ByteBuffer bb = buffer(b);
		final int ifd = bb.getInt(4);
		return ifd + 2 + 12 * (bb.getShort(ifd) & 0xffff);
	}

	private Path write(final String name, final byte[] b) throws IOException {
		final Path f = dir.resolve(name);
		Files.write(f, b);
		return f;
	}

	private static void assertRefusedQuickly(final Path f, final String words) {
		final OverlapLensException e = assertTimeoutPreemptively(Duration.ofSeconds(20), () -> assertThrows(
			OverlapLensException.class, () -> ImageRegions.open(f, 1)));
		assertTrue(e.getMessage().startsWith(f.toString()) && e.getMessage().contains(words), e.getMessage());
	}

	@Test
	void aNextDirectoryPastTheEndOfTheFileIsRefused() throws IOException {
		final byte[] b = tiff(1);
		buffer(b).putInt(nextLink(b), 0x99c7_9a22); // the offset the fuzzer found: ~2.6 GB into a 1 kB file
		assertRefusedQuickly(write("past_end.tif", b), "runs past the end");
		// the fuzzer's own input (a mutated 16-bit seed), on which ImageJ never returned
		try (java.io.InputStream in = getClass().getResourceAsStream(
			"/org/overlaplens/pipeline/FeaturesPipelineFuzzTestInputs/run/ifd_past_end_hang"))
		{
			assertRefusedQuickly(write("fuzz_hang.tif", in.readAllBytes()), "runs past the end");
		}
	}

	@Test
	void aDirectoryChainThatLoopsIsRefused() throws IOException {
		final byte[] b = tiff(1);
		buffer(b).putInt(nextLink(b), buffer(b).getInt(4)); // back to the first IFD
		assertRefusedQuickly(write("loop.tif", b), "loop");
	}

	@Test
	void aTruncatedDirectoryIsRefused() throws IOException {
		final byte[] b = tiff(1);
		final int ifd = buffer(b).getInt(4);
		final byte[] cut = java.util.Arrays.copyOf(b, ifd + 20); // IFD entries cut short
		assertRefusedQuickly(write("truncated.tif", cut), "runs past the end");
	}

	@Test
	void validImagesAndStacksPass() throws IOException {
		TiffIfdChain.check(write("one.tif", tiff(1)));
		TiffIfdChain.check(write("three.tif", tiff(3)));
		assertEquals(24, ImageRegions.open(dir.resolve("three.tif"), 2).width());
		TiffIfdChain.check(write("not_a_tiff.png", new byte[] { (byte) 0x89, 'P', 'N', 'G' }));
		TiffIfdChain.check(write("empty.tif", new byte[0]));
	}
}
