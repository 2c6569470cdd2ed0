package org.overlaplens.render;

import java.net.URI;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Locale;
import java.util.regex.Pattern;

import org.overlaplens.OverlapLensException;

/**
 * A tile spec's imageUrl as a local file: {@code file:} URLs ({@code file:///abs}, {@code file:/abs}) and plain
 * paths (relative ones against the folder of the specs file). Other schemes (http:, s3:, n5:, ...) are refused:
 * OverlapLens reads tile images from the file system only.
 */
public final class ImageUrl {

	private ImageUrl() {}

	/** A scheme of two or more letters, so a Windows drive ("C:") is a path. */
	private static final Pattern SCHEME = Pattern.compile("^([A-Za-z][A-Za-z0-9+.-]+):.*");

	public static Path toPath(final String url, final Path baseFolder, final Object file, final String tileId) {
		final java.util.regex.Matcher m = SCHEME.matcher(url);
		if (m.matches() && !m.group(1).toLowerCase(Locale.ROOT).equals("file"))
			throw OverlapLensException.inFile(file, "tile " + tileId + ": image URL scheme '" + m.group(1) + ":' is not " +
				"supported (" + url + "); OverlapLens reads local files: use file: URLs or paths");
		try {
			if (!m.matches()) return against(baseFolder, Paths.get(url));
			try {
				final URI uri = new URI(url);
				if (uri.getAuthority() != null && !uri.getAuthority().isEmpty() && !"localhost".equals(uri.getAuthority()))
					throw OverlapLensException.inFile(file, "tile " + tileId + ": image URL " + url + " names the host '" +
						uri.getAuthority() + "'; OverlapLens reads local files only");
				if (uri.getPath() == null) throw new java.net.URISyntaxException(url, "no path");
				return Paths.get(uri.getPath());
			}
			catch (final java.net.URISyntaxException e) {
				// render writes unescaped paths too ("file:/data/my tiles/a.tif")
				String s = url.substring(5);
				if (s.startsWith("//")) {
					s = s.substring(2);
					if (!s.startsWith("/")) throw OverlapLensException.inFile(file, "tile " + tileId + ": image URL " + url +
						" names a host; OverlapLens reads local files only");
				}
				return against(baseFolder, Paths.get(s)); // "file:tiles/a.tif" is relative, as a plain path
			}
		}
		catch (final InvalidPathException e) {
			throw OverlapLensException.inFile(file, "tile " + tileId + ": image URL " + url + " is not a valid path");
		}
	}

	private static Path against(final Path baseFolder, final Path p) {
		return p.isAbsolute() || baseFolder == null ? p : baseFolder.resolve(p).normalize();
	}

	/** The file: URL render writes for a local file. */
	public static String of(final Path path) {
		return path.toAbsolutePath().normalize().toUri().toString();
	}
}
