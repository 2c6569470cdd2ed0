package org.overlaplens.fiji;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;

/**
 * Where a Fiji command writes when a macro gives no {@code out}: beside the project, named after it, never
 * over anything that is there already ({@code project-lens}, then {@code project-lens-2}, ...), so a
 * macro that leaves {@code out} out neither fails silently nor loses an earlier output.
 */
final class DefaultOutput {

	private DefaultOutput() {}

	/** A file parameter left empty: null from a macro, possibly an empty path from a dialog's text field. */
	static boolean unset(final File f) {
		return f == null || f.getPath().trim().isEmpty();
	}

	/** {@code <project dir>/<project name without extension><suffix>[-N]<extension>}, the first that does not exist. */
	static File besideProject(final File project, final String suffix, final String extension) {
		final Path p = project.getAbsoluteFile().toPath();
		final Path dir = p.getParent();
		String base = p.getFileName().toString();
		final int dot = base.lastIndexOf('.');
		if (dot > 0) base = base.substring(0, dot);
		for (int n = 1;; n++) {
			final Path candidate = dir.resolve(base + suffix + (n == 1 ? "" : "-" + n) + extension);
			if (!Files.exists(candidate, LinkOption.NOFOLLOW_LINKS)) return candidate.toFile();
		}
	}
}
