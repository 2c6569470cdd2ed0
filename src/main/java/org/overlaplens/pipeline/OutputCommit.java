package org.overlaplens.pipeline;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;

/**
 * The swap of a run's staged outputs into place, through a journal ({@value #JOURNAL}): written atomically
 * once everything is staged, it lists the moves (staged file -> output name), the earlier outputs to delete
 * (with the SHA-256 they must still have), the folders to create and to remove (if empty) and the new
 * manifest. Its appearance is the run's commit point: a run killed before it leaves the earlier outputs as they
 * were (its staged files are removed by the next run); a run killed after it is completed by the next run,
 * which replays the journal (each step can be repeated). Called only under the folder's {@link OutputLock}.
 */
final class OutputCommit {

	static final String JOURNAL = ".overlaplens-commit.json";
	private static final String STAGED = "-staged.tmp";

	/** A test's simulated crash: called after step k of the swap (0 = journal written); may throw. */
	static volatile java.util.function.IntConsumer afterStep = k -> {};

	private OutputCommit() {}

	/** The staged name of output {@code name}: {@code .NAME.overlaplens-PID-staged.tmp}. */
	static String stagedName(final String name) {
		return "." + name + ".overlaplens-" + ProcessHandle.current().pid() + STAGED;
	}

	static boolean inProgress(final Path dir) {
		return Files.exists(dir.resolve(JOURNAL), LinkOption.NOFOLLOW_LINKS);
	}

	static void commit(final Path dir, final Map<String, String> moves, final Map<String, String> delete,
		final Collection<String> createFolders, final Collection<String> removeFolders, final String manifest)
	{
		final Map<String, Object> j = new LinkedHashMap<>();
		j.put("moves", new LinkedHashMap<String, Object>(moves));
		j.put("delete", new LinkedHashMap<String, Object>(delete));
		j.put("create_folders", new ArrayList<Object>(createFolders));
		j.put("remove_folders", new ArrayList<Object>(removeFolders));
		j.put("manifest", manifest);
		AtomicFiles.writeString(dir.resolve(JOURNAL), Json.write(j));
		afterStep.accept(0);
		replay(dir, j);
	}

	/**
	 * What a killed run left (the caller holds the lock, so no run is writing): a journal is replayed, then
	 * every staged file is removed, and the temporaries of dead processes.
	 */
	static void recover(final Path dir) {
		final Path journal = dir.resolve(JOURNAL);
		if (Files.isRegularFile(journal, LinkOption.NOFOLLOW_LINKS)) {
			Object j;
			try {
				j = Json.parse(new String(Files.readAllBytes(journal), StandardCharsets.UTF_8));
			}
			catch (final IOException | Json.ParseException e) {
				// written atomically, so never half; unreadable, it commits nothing
				j = null;
			}
			if (j instanceof Map) replay(dir, asMap(j));
			else deleteOrFail(journal);
		}
		try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, ".*.overlaplens-*" + STAGED)) {
			for (final Path p : ds) deleteOrFail(p);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(dir, "cannot list the output folder: " + AtomicFiles.describe(e));
		}
		AtomicFiles.removeStaleTemporaries(dir);
	}

	@SuppressWarnings("unchecked")
	private static Map<String, Object> asMap(final Object o) {
		return o instanceof Map ? (Map<String, Object>) o : new LinkedHashMap<>();
	}

	@SuppressWarnings("unchecked")
	private static List<Object> asList(final Object o) {
		return o instanceof List ? (List<Object>) o : new ArrayList<>();
	}

	/** Each step again where it is not done yet; the journal goes last. */
	private static void replay(final Path dir, final Map<String, Object> j) {
		for (final Object f : asList(j.get("create_folders"))) if (inside(f)) try {
			Files.createDirectories(dir.resolve((String) f));
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(dir.resolve((String) f), "cannot create the folder: " + AtomicFiles.describe(e));
		}
		int k = 1;
		for (final Map.Entry<String, Object> m : asMap(j.get("moves")).entrySet()) {
			if (!inside(m.getKey()) || !inside(m.getValue())) continue;
			final Path from = dir.resolve((String) m.getValue());
			if (Files.isRegularFile(from, LinkOption.NOFOLLOW_LINKS)) AtomicFiles.moveIntoPlace(from, dir.resolve(m.getKey()));
			afterStep.accept(k++);
		}
		for (final Map.Entry<String, Object> d : asMap(j.get("delete")).entrySet()) {
			if (!inside(d.getKey())) continue;
			final Path p = dir.resolve(d.getKey());
			// only as the earlier run wrote it
			if (Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS) && String.valueOf(d.getValue()).equals(Checksums.sha256(p)))
				deleteOrFail(p);
		}
		for (final Object f : asList(j.get("remove_folders"))) if (inside(f)) removeEmptyFolders(dir, (String) f);
		if (j.get("manifest") instanceof String) AtomicFiles.writeString(dir.resolve(OutputFolder.MANIFEST), (String) j
			.get("manifest"));
		deleteOrFail(dir.resolve(JOURNAL));
	}

	/** A relative name inside the folder (a journal is ours, but is checked as the manifest is). */
	private static boolean inside(final Object o) {
		return o instanceof String && !((String) o).contains("..") && !Path.of((String) o).isAbsolute();
	}

	private static void deleteOrFail(final Path p) {
		try {
			Files.deleteIfExists(p);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(p, "cannot delete: " + AtomicFiles.describe(e));
		}
	}

	/** rel and its parents up to dir, each only if empty (TrakEM2 may have filled the mipmaps). */
	static void removeEmptyFolders(final Path dir, final String rel) {
		Path p = dir.resolve(rel).normalize();
		final Path root = dir.toAbsolutePath().normalize();
		while (p != null && p.toAbsolutePath().normalize().startsWith(root) && !p.toAbsolutePath().normalize().equals(root)) {
			try {
				Files.deleteIfExists(p);
			}
			catch (final IOException notEmpty) {
				return;
			}
			p = p.getParent();
		}
	}
}
