package org.overlaplens;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.overlaplens.pipeline.OutputFolder;

/**
 * The one output path of DEVELOPERS.md ("Outputs"): encoders return bytes or write to the stream they are
 * handed; only util.AtomicFiles (a single output file) and the output folder (pipeline.OutputFolder with its
 * journal OutputCommit and lock OutputLock) open, move or delete files. A source scan as {@link LayeringTest}'s:
 * any other main class that writes a file itself, or an encoder package that hands AtomicFiles a path, fails.
 */
class OutputWritersTest {

	static final Path MAIN = LayeringTest.MAIN;
	/** The Spark module's sources (beside the plugin's in the same checkout). */
	static final Path SPARK = Paths.get("spark/src/main/java/org/overlaplens");

	/** The only files that may open a file for writing, move or delete one. */
	static final Set<String> WRITERS = new HashSet<>(Arrays.asList("util/AtomicFiles.java",
		"pipeline/OutputFolder.java", "pipeline/OutputCommit.java", "pipeline/OutputLock.java"));

	/** The package that may hand AtomicFiles a path: the pipelines (one output file each, or the folder's). */
	static final String PATH_OWNER = "pipeline";

	/** Java's and ImageJ's ways of writing, moving or deleting a file (not AtomicFiles' own methods). */
	static final Pattern WRITES = Pattern.compile("(?<![A-Za-z])Files\\s*\\.\\s*(write|writeString|newOutputStream|" +
		"newBufferedWriter|copy|move|createFile|createTempFile|createDirector\\w*|createLink|createSymbolicLink|" +
		"delete\\w*|setLastModifiedTime|setPosixFilePermissions)\\s*\\(|new\\s+(java\\.io\\.)?(FileOutputStream|" +
		"FileWriter)\\s*\\(|new\\s+(java\\.io\\.)?(PrintWriter|PrintStream)\\s*\\(\\s*(new\\s+File|[\\w.]*\\.toFile\\(" +
		"|[\\w.]*(file|File|path|Path)\\s*[,)])|new\\s+(java\\.io\\.)?RandomAccessFile\\s*\\([^;]*\"rw|StandardOpenOption" +
		"\\s*\\.\\s*(WRITE|APPEND|CREATE|CREATE_NEW|TRUNCATE_EXISTING|DELETE_ON_CLOSE)|ImageIO\\s*\\.\\s*write\\s*\\(" +
		"[^;]*(\\.toFile\\(\\)|new\\s+File\\s*\\()|\\bFileSaver\\b|\\bIJ\\s*\\.\\s*save|\\.toFile\\(\\)\\s*\\.\\s*" +
		"(delete|createNewFile|mkdirs?|renameTo)\\s*\\(");

	/** AtomicFiles' methods that write, move, create or delete under a path they are given. */
	static final Pattern ATOMIC_WRITES = Pattern.compile("\\bAtomicFiles\\s*\\.\\s*(write|writeBytes|writeString|" +
		"moveIntoPlace|temporary|createFolders|createMissingFolders|removeFolders|removeStaleTemporaries)\\s*\\(");

	@Test
	void onlyTheOutputFolderAndAtomicFilesOpenFilesForWriting() throws IOException {
		final List<String> violations = new ArrayList<>();
		for (final Path root : new Path[] { MAIN, SPARK }) {
			if (!Files.isDirectory(root)) continue;
			for (final Path f : sources(root)) {
				final String rel = root.relativize(f).toString().replace('\\', '/');
				final String code = LayeringTest.code(f);
				if (root == MAIN && WRITERS.contains(rel)) continue;
				final Matcher m = WRITES.matcher(code);
				while (m.find()) violations.add(rel + ": " + m.group().trim());
				final String pkg = rel.contains("/") ? rel.substring(0, rel.indexOf('/')) : "";
				final Matcher a = ATOMIC_WRITES.matcher(code);
				if (root == MAIN && !pkg.equals(PATH_OWNER) && !WRITERS.contains(rel)) while (a.find()) violations.add(rel + ": " + a.group()
					.trim() + " (an encoder returns its content; the pipeline writes it)");
			}
		}
		assertEquals(new ArrayList<String>(), violations, "writes outside the one output path");
	}

	/** The output folder hands out no path to write to: a writer gets {@code write(name, encoder)} only. */
	@Test
	void theOutputFolderGivesNoWriterAPath() {
		final List<String> paths = new ArrayList<>();
		for (final Method m : OutputFolder.class.getMethods())
			if (Modifier.isPublic(m.getModifiers()) && m.getDeclaringClass() == OutputFolder.class && Path.class
				.isAssignableFrom(m.getReturnType()) && !m.getName().equals("dir")) paths.add(m.getName());
		assertEquals(new ArrayList<String>(), paths);
	}

	@Test
	void theScanSeesAWriteAndIgnoresAtomicFilesAndReads() {
		for (final String w : new String[] { "Files.write(p, b);", "Files.newOutputStream(p)", "new FileOutputStream(f)",
			"Files.move(a, b)", "Files.deleteIfExists(p)", "new PrintWriter(new File(\"x\"))", "new PrintWriter(file)",
			"ImageIO.write(img, \"png\", out.toFile())", "new FileSaver(imp).saveAsTiff(s)", "StandardOpenOption.WRITE",
			"new RandomAccessFile(f, \"rw\")", "Files.createDirectories(d)" })
			assertTrue(WRITES.matcher(w).find(), w);
		for (final String r : new String[] { "AtomicFiles.writeBytes(p, b)", "Files.readAllBytes(p)",
			"ImageIO.write(img, \"png\", bytes)", "new RandomAccessFile(f, \"r\")", "Files.newBufferedReader(p)",
			"new PrintWriter(System.out, true)", "StandardOpenOption.READ" })
			assertTrue(!WRITES.matcher(r).find(), r);
		assertTrue(ATOMIC_WRITES.matcher("AtomicFiles.writeString(file, text)").find());
		assertTrue(!ATOMIC_WRITES.matcher("AtomicFiles.sameFile(a, b)").find());
	}

	private static List<Path> sources(final Path root) throws IOException {
		try (Stream<Path> files = Files.walk(root)) {
			return files.filter(p -> p.toString().endsWith(".java")).sorted().collect(Collectors.toList());
		}
	}
}
