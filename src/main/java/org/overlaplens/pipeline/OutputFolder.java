package org.overlaplens.pipeline;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.TrakEM2ProjectWriter;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;

/**
 * An output folder that a command ({@code estimate}, {@code fit}) fills with files of fixed names. A run
 * replaces or deletes only files it can prove an earlier run wrote: the manifest {@value #MANIFEST} lists
 * the name and SHA-256 of every file (and the folders) the last run left. A file of an output name that is
 * not in the manifest, or whose content changed since (a corrected.xml annotated in TrakEM2, the user's
 * own matches.csv in {@code --out .}), makes the run refuse up front, before anything is written.
 */
public final class OutputFolder {

	static final String MANIFEST = ".overlaplens-outputs.json";

	private final Path dir;
	private final String command;
	private final Set<String> names;
	/** What the manifest says the last run left: name -> SHA-256, and folders it created. */
	private final Map<String, String> previous;
	private final Set<String> previousFolders;
	private final Set<String> folders = new LinkedHashSet<>();
	/** Files this run wrote through {@link #writeString} or {@link #moveIntoPlace}. */
	private final Set<String> written = new LinkedHashSet<>();
	/** Temporaries of outputs not yet moved into place, and folders this run made: both go if the run fails. */
	private final Set<Path> pending = new LinkedHashSet<>();
	private final List<Path> madeFolders = new ArrayList<>();
	/** True once the earlier run's files are gone: every output file in the folder is then this run's. */
	private boolean cleared;

	private OutputFolder(final Path dir, final String command, final Collection<String> names,
		final Map<String, String> previous, final Set<String> previousFolders)
	{
		this.dir = dir;
		this.command = command;
		this.names = new LinkedHashSet<>(names);
		this.previous = previous;
		this.previousFolders = previousFolders;
	}

	/**
	 * Checks the folder, refusing with one line naming the file any output name that an earlier run of this
	 * tool did not write or that changed since. Changes nothing; see {@link #prepare}.
	 *
	 * @param names every file name the command may write into the folder
	 */
	public static OutputFolder open(final Path dir, final String command, final Collection<String> names) {
		if (Files.exists(dir) && !Files.isDirectory(dir)) throw OverlapLensException.inFile(dir, "exists and is not a folder");
		final Map<String, String> previous = new LinkedHashMap<>();
		final Set<String> previousFolders = new LinkedHashSet<>();
		readManifest(dir.resolve(MANIFEST), previous, previousFolders);
		for (final String name : names) {
			final Path p = dir.resolve(name);
			if (!Files.exists(p, LinkOption.NOFOLLOW_LINKS)) continue;
			final String sha = previous.get(name);
			if (sha == null || Files.isSymbolicLink(p) || !Files.isRegularFile(p))
				throw OverlapLensException.inFile(p, "exists and was not written by an earlier " + command + " run " +
					"into this folder; " + command + " would replace it: move it away or choose another --out");
			if (!sha.equals(Checksums.sha256(p))) throw OverlapLensException.inFile(p, "has changed since " + command +
				" wrote it (edited?); " + command + " would replace it: move it away or choose another --out");
		}
		return new OutputFolder(dir, command, names, previous, previousFolders);
	}

	/**
	 * Creates the folder if needed, checks it is writable and removes the temporaries of killed runs; done
	 * before the first write (a run refused earlier leaves no folder behind).
	 */
	public void prepare() {
		if (prepared) return;
		AtomicFiles.createFolders(dir, "the output folder");
		AtomicFiles.removeStaleTemporaries(dir);
		prepared = true;
	}

	private boolean prepared;

	public Path dir() {
		return dir;
	}

	public Path path(final String name) {
		return dir.resolve(name);
	}

	/**
	 * Refuses, before the folder is even opened, an input that is one of the output files {@code names} of
	 * {@code dir} (a project that is DIR/corrected.xml would be lost).
	 *
	 * @param command what replaces the outputs, for the message ("estimate")
	 */
	public static void refuseBeingAnOutput(final Path input, final Path dir, final String command,
		final Collection<String> names)
	{
		for (final String name : names)
			if (AtomicFiles.sameFile(input, dir.resolve(name))) throw OverlapLensException.inFile(input, "is " + name +
				" in the output folder " + dir + ", which " + command + " replaces; choose another --out");
	}

	/** Refuses an input (the project, a tile image, the matches) that is one of the output files. */
	public void refuseInput(final Path input, final String what) {
		for (final String name : names)
			if (AtomicFiles.sameFile(input, dir.resolve(name))) throw OverlapLensException.inFile(input, "is the " + what +
				" and also " + name + " in the output folder " + dir + ", which " + command + " replaces; choose another --out");
	}

	/**
	 * Deletes every file and (empty) folder the earlier run left, after checking once more that each is as
	 * that run wrote it.
	 */
	public void removeEarlierOutputs() {
		prepare();
		for (final String name : names) delete(name);
		for (final String f : previousFolders) removeEmptyFolders(f);
		cleared = true;
	}

	/** Deletes one output file if this run or the earlier one (unchanged since) wrote it. */
	public void delete(final String name) {
		final Path p = dir.resolve(name);
		if (!Files.exists(p, LinkOption.NOFOLLOW_LINKS)) return;
		if (!cleared) {
			final String sha = previous.get(name);
			if (sha == null || Files.isSymbolicLink(p) || !sha.equals(Checksums.sha256(p))) return;
		}
		try {
			Files.deleteIfExists(p);
		}
		catch (final IOException ignored) {
			// it stays; the manifest then no longer vouches for it
		}
	}

	/** Writes one output file (atomically) and vouches for it in the manifest. */
	public void writeString(final String name, final String text) {
		prepare();
		AtomicFiles.writeString(dir.resolve(name), text);
		written.add(name);
	}

	/** A folder (relative to this one) that this run created, e.g. the corrected project's mipmaps folder. */
	public void createdFolder(final String relative) {
		folders.add(relative);
	}

	/**
	 * The same, with the folders actually made for it (innermost last, as
	 * {@link TrakEM2ProjectWriter#createMipmapsFolder} returns them): removed again if the run fails.
	 */
	public void createdFolder(final String relative, final List<Path> made) {
		madeFolders.addAll(made);
		createdFolder(relative);
	}

	/** A temporary file for output {@code name}, to be moved into place with {@link #moveIntoPlace}. */
	public Path temporary(final String name) {
		final Path target = dir.resolve(name);
		final Path tmp;
		try {
			tmp = AtomicFiles.temporary(target);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(target, "cannot write: " + AtomicFiles.describe(e));
		}
		pending.add(tmp);
		return tmp;
	}

	/** Moves a temporary from {@link #temporary} into place as output {@code name}. */
	public void moveIntoPlace(final Path temporary, final String name) {
		AtomicFiles.moveIntoPlace(temporary, dir.resolve(name));
		pending.remove(temporary);
		written.add(name);
	}

	/**
	 * After a failed run: deletes the outputs {@code discard} (those a failed run must not leave, e.g. a
	 * result.json), the pending temporaries and the folders this run made, then says why in {@code error.txt}
	 * and records the folder. A folder that cannot be written to any more keeps the original error the user's.
	 */
	public void failed(final String why, final String... discard) {
		for (final String name : discard) delete(name);
		for (final Path p : pending) try {
			Files.deleteIfExists(p);
		}
		catch (final IOException ignored) {
			// nothing to clean up
		}
		pending.clear();
		TrakEM2ProjectWriter.removeFolders(madeFolders);
		try {
			writeString("error.txt", why + "\n");
			record();
		}
		catch (final RuntimeException ignored) {
			// the folder itself is the problem; the original error says more
		}
	}

	/** Writes the manifest: every output file now in the folder that this run (or the unchanged earlier one) left. */
	public void record() {
		if (!Files.isDirectory(dir)) return;
		final Map<String, Object> files = new LinkedHashMap<>();
		for (final String name : names) {
			final Path p = dir.resolve(name);
			if (!Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) continue;
			final String sha = Checksums.sha256(p);
			if (cleared || written.contains(name) || sha.equals(previous.get(name))) files.put(name, sha);
		}
		final List<String> fs = new ArrayList<>(folders);
		if (!cleared) for (final String f : previousFolders) if (!fs.contains(f) && Files.isDirectory(dir.resolve(f)))
			fs.add(f);
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("written_by", "overlap-lens " + command);
		m.put("files", files);
		m.put("folders", fs);
		AtomicFiles.writeString(dir.resolve(MANIFEST), Json.write(m));
	}

	/** rel and its parents up to this folder, each only if empty (TrakEM2 may have filled the mipmaps). */
	private void removeEmptyFolders(final String rel) {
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

	@SuppressWarnings("unchecked")
	private static void readManifest(final Path file, final Map<String, String> files, final Set<String> folders) {
		if (!Files.isRegularFile(file)) return;
		final Object root;
		try {
			root = Json.parse(new String(Files.readAllBytes(file), StandardCharsets.UTF_8));
		}
		catch (final IOException | Json.ParseException e) {
			// a garbled manifest vouches for nothing: every existing output is then refused
			return;
		}
		if (!(root instanceof Map)) return;
		final Object f = ((Map<String, Object>) root).get("files"), d = ((Map<String, Object>) root).get("folders");
		if (f instanceof Map) for (final Map.Entry<String, Object> e : ((Map<String, Object>) f).entrySet())
			if (e.getValue() instanceof String) files.put(e.getKey(), (String) e.getValue());
		if (d instanceof List) for (final Object o : (List<Object>) d) {
			// only folders inside this one
			if (o instanceof String && !((String) o).contains("..") && !Path.of((String) o).isAbsolute())
				folders.add((String) o);
		}
	}
}
