package org.overlaplens.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.nio.file.Paths;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

class ImageUrlTest {

	final Path base = Paths.get("/data/specs");

	@Test
	void fileUrlsAndPathsAreLocalFiles() {
		assertEquals(Paths.get("/data/a b.tif"), ImageUrl.toPath("file:///data/a%20b.tif", base, "s.json", "t"));
		assertEquals(Paths.get("/data/a.tif"), ImageUrl.toPath("file:/data/a.tif", base, "s.json", "t"));
		assertEquals(Paths.get("/data/my tiles/a.tif"), ImageUrl.toPath("file:/data/my tiles/a.tif", base, "s.json", "t"));
		assertEquals(Paths.get("/data/specs/tiles/a.tif"), ImageUrl.toPath("tiles/a.tif", base, "s.json", "t"));
		assertEquals(Paths.get("/x/a.tif"), ImageUrl.toPath("/x/a.tif", base, "s.json", "t"));
		// a relative file: URL is relative to the specs' folder, as a relative path is, not to the working folder
		assertEquals(Paths.get("/data/specs/tiles/a.tif"), ImageUrl.toPath("file:tiles/a.tif", base, "s.json", "t"));
		assertEquals(Paths.get("/data/specs/my tiles/a.tif"), ImageUrl.toPath("file:my tiles/a.tif", base, "s.json", "t"));
		final Path p = Paths.get("/tmp/some dir/x.tif");
		assertEquals(p, ImageUrl.toPath(ImageUrl.of(p), base, "s.json", "t"));
	}

	@Test
	void otherSchemesAreRefusedInOneLine() {
		for (final String url : new String[] { "http://renderer:8080/render-ws/v1/x.jpg", "https://h/x.png",
			"s3://bucket/x.tif", "n5://x" })
		{
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> ImageUrl.toPath(url, base,
				"specs.json", "tile7"));
			assertTrue(e.getMessage().startsWith("specs.json: tile tile7: image URL scheme '"), e.getMessage());
			assertTrue(!e.getMessage().contains("\n"));
		}
		final OverlapLensException host = assertThrows(OverlapLensException.class, () -> ImageUrl.toPath(
			"file://server/share/a.tif", base, "specs.json", "t"));
		assertTrue(host.getMessage().contains("names the host 'server'"), host.getMessage());
		final OverlapLensException unescaped = assertThrows(OverlapLensException.class, () -> ImageUrl.toPath(
			"file://server/my share/a.tif", base, "specs.json", "t"));
		assertTrue(unescaped.getMessage().contains("names a host"), unescaped.getMessage());
	}
}
