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
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Encoder;
import org.overlaplens.util.Json;

/**
 * An output folder that a command ({@code estimate}, {@code fit}) fills with files of fixed names. A run
 * replaces or deletes only files it can prove an earlier run wrote: the manifest {@value #MANIFEST} lists
 * the name and SHA-256 of every file (and the folders) the last run left. A file of an output name that is
 * not in the manifest, or whose content changed since (a corrected.xml annotated in TrakEM2, the user's
 * own matches.csv in {@code --out .}), makes the run refuse up front, before anything is written.
 * <p>
 * Nothing an earlier run left changes before this run has succeeded: every output is written under a staged
 * name beside its place ({@code .NAME.overlaplens-PID-staged.tmp}, same folder, so relative paths in the
 * files hold), and {@link #record} swaps them in through a journal ({@link OutputCommit}): a run that fails or
 * is killed at any moment leaves the earlier outputs byte-identical, or (killed during the swap) the next run
 * completes the swap from the journal. One run at a time: {@link OutputLock}. Under the lock every staged file
 * and journal in the folder is a dead run's, so {@link #open} clears them (and dead runs' temporaries).
 */
public final class OutputFolder implements AutoCloseable {

	static final String MANIFEST = ".overlaplens-outputs.json";

	private final Path dir;
	private final String command;
	private final Set<String> names;
	/** What the manifest says the last run left: name -> SHA-256, and folders it created. */
	private final Map<String, String> previous;
	private final Set<String> previousFolders;
	private final Set<String> folders = new LinkedHashSet<>();
	/** Outputs of this run under their staged names (name -> staged file), swapped in by {@link #record}. */
	private final Map<String, Path> staged = new LinkedHashMap<>();
	/** Earlier outputs this run deletes when it succeeds (beside all of them once {@link #cleared}). */
	private final Set<String> deletions = new LinkedHashSet<>();
	/** Folders made during the run (the 2-argument {@link #createdFolder}): they go if the run fails. */
	private final List<Path> madeFolders = new ArrayList<>();
	/** True once the earlier run's files are to be replaced: every output the run leaves is then this run's. */
	private boolean cleared;
	private boolean prepared;
	private OutputLock lock;

	private OutputFolder(final Path dir, final String command, final Collection<String> names,
		final Map<String, String> previous, final Set<String> previousFolders, final OutputLock lock)
	{
		this.dir = dir;
		this.command = command;
		this.names = new LinkedHashSet<>(names);
		this.previous = previous;
		this.previousFolders = previousFolders;
		this.lock = lock;
	}

	/**
	 * Checks the folder, refusing with one line naming the file any output name that an earlier run of this
	 * tool did not write or that changed since. An existing folder is locked from here on (a second run is
	 * refused at once) and what a killed run left is cleared up: its swap completed, its staged files and
	 * temporaries removed; no output changes. {@link #close} releases the lock; {@link #prepare} creates
	 * a folder that does not exist yet.
	 *
	 * @param names every file name the command may write into the folder
	 */
	public static OutputFolder open(final Path dir, final String command, final Collection<String> names) {
		if (Files.exists(dir) && !Files.isDirectory(dir)) throw OverlapLensException.inFile(dir, "exists and is not a folder");
		OutputLock lock = null;
		if (Files.isDirectory(dir)) {
			lock = OutputLock.take(dir, command);
			try {
				OutputCommit.recover(dir);
			}
			catch (final RuntimeException e) {
				lock.close();
				throw e;
			}
		}
		final Map<String, String> previous = new LinkedHashMap<>();
		final Set<String> previousFolders = new LinkedHashSet<>();
		try {
			check(dir, command, names, previous, previousFolders);
		}
		catch (final RuntimeException e) {
			if (lock != null) lock.close();
			throw e;
		}
		return new OutputFolder(dir, command, names, previous, previousFolders, lock);
	}

	/** Reads the manifest into previous / previousFolders and refuses outputs it does not vouch for. */
	private static void check(final Path dir, final String command, final Collection<String> names,
		final Map<String, String> previous, final Set<String> previousFolders)
	{
		previous.clear();
		previousFolders.clear();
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
	}

	/**
	 * Creates the folder if needed, locks it and checks it is writable; done once every check that can come
	 * before the work has passed (a run refused earlier leaves no folder behind, and changes none).
	 */
	public void prepare() {
		if (prepared) return;
		if (lock == null) {
			AtomicFiles.createFolders(dir, "the output folder");
			lock = OutputLock.take(dir, command);
			// another run may have filled the folder between open and now
			OutputCommit.recover(dir);
			check(dir, command, names, previous, previousFolders);
		}
		else if (!Files.isWritable(dir)) throw OverlapLensException.inFile(dir,
			"the output folder is not writable: permission denied");
		prepared = true;
	}

	/** Whether the run got as far as {@link #prepare}: only then does a failure leave an error.txt. */
	public boolean prepared() {
		return prepared;
	}

	public Path dir() {
		return dir;
	}

	/**
	 * Where this run writes output {@code name}: its staged name beside its place, moved there by
	 * {@link #record} when the run succeeds. Only {@link #write} writes there: no writer sees the path.
	 */
	private Path path(final String name) {
		prepare();
		return staged.computeIfAbsent(name, n -> {
			final Path p = dir.resolve(OutputCommit.stagedName(n));
			try {
				// an earlier run of this process (Fiji) that failed without cleaning up
				Files.deleteIfExists(p);
			}
			catch (final IOException e) {
				throw OverlapLensException.inFile(dir.resolve(n), "cannot write: " + AtomicFiles.describe(e));
			}
			return p;
		});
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
	 * Marks every file and (empty) folder the earlier run left for replacement: they go when this run
	 * succeeds ({@link #record}), after checking once more that each is as that run wrote it; until then they
	 * stay as they are.
	 */
	public void removeEarlierOutputs() {
		prepare();
		cleared = true;
	}

	/** This run leaves no output {@code name}: its staged file goes now, the earlier one when the run succeeds. */
	public void delete(final String name) {
		final Path p = staged.remove(name);
		if (p != null) deleteQuietly(p);
		deletions.add(name);
	}

	/**
	 * Writes one output file (staged until the run succeeds) from what {@code content} writes to the stream
	 * it is handed, and vouches for it in the manifest: the one way an output of a folder is written.
	 */
	public void write(final String name, final Encoder content) {
		AtomicFiles.write(path(name), content);
	}

	/** {@link #write} of UTF-8 text. */
	public void writeString(final String name, final String text) {
		write(name, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
	}

	/** {@link #write} of bytes made already (a PNG encoded once for its file and the page). */
	public void writeBytes(final String name, final byte[] bytes) {
		write(name, out -> out.write(bytes));
	}

	/** A folder (relative to this one) that this run leaves, e.g. the corrected project's mipmaps folder. */
	public void createdFolder(final String relative) {
		folders.add(relative);
	}

	/**
	 * The same, for a folder the caller made already (innermost last, as
	 * {@link AtomicFiles#createMissingFolders} returns them): removed again if the run fails.
	 */
	public void createdFolder(final String relative, final List<Path> made) {
		madeFolders.addAll(made);
		createdFolder(relative);
	}

	/**
	 * After a failed run: deletes this run's staged files and the folders it made, and leaves every earlier
	 * output as it was; a run that had started its work ({@link #prepare}) says why in {@code error.txt}.
	 * Releases the lock. A folder that cannot be written to any more keeps the original error the user's.
	 *
	 * @param discard no longer used: a failed run removes no earlier output
	 */
	public void failed(final String why, final String... discard) {
		try {
			if (!prepared || OutputCommit.inProgress(dir)) return; // a swap under way is completed by the next run
			for (final Path p : staged.values()) deleteQuietly(p);
			staged.clear();
			AtomicFiles.removeFolders(madeFolders);
			final Path error = dir.resolve("error.txt");
			if (names.contains("error.txt") && (!Files.exists(error, LinkOption.NOFOLLOW_LINKS) || previous.containsKey(
				"error.txt")))
			{
				AtomicFiles.writeString(error, why + "\n");
				final Map<String, Object> files = new LinkedHashMap<>();
				for (final String name : names) {
					final Path p = dir.resolve(name);
					if (!Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS)) continue;
					final String sha = Checksums.sha256(p);
					if (name.equals("error.txt") || sha.equals(previous.get(name))) files.put(name, sha);
				}
				final List<String> fs = new ArrayList<>();
				for (final String f : previousFolders) if (Files.isDirectory(dir.resolve(f))) fs.add(f);
				AtomicFiles.writeString(dir.resolve(MANIFEST), Json.write(manifest(files, fs)));
			}
		}
		catch (final RuntimeException ignored) {
			// the folder itself is the problem; the original error says more
		}
		finally {
			close();
		}
	}

	/**
	 * The run succeeded: swaps this run's staged outputs in, deletes the earlier ones it does not replace,
	 * writes the manifest (every output file now in the folder that this run or the unchanged earlier one
	 * left) and releases the lock.
	 */
	public void record() {
		if (!Files.isDirectory(dir)) return;
		prepare();
		final Map<String, String> moves = new LinkedHashMap<>();
		final Map<String, Object> files = new LinkedHashMap<>();
		for (final String name : names) {
			final Path s = staged.get(name);
			if (s != null && Files.isRegularFile(s, LinkOption.NOFOLLOW_LINKS)) {
				moves.put(name, s.getFileName().toString());
				files.put(name, Checksums.sha256(s));
			}
		}
		final Map<String, String> delete = new LinkedHashMap<>();
		for (final String name : names) {
			if (moves.containsKey(name)) continue;
			final Path p = dir.resolve(name);
			if (!Files.isRegularFile(p, LinkOption.NOFOLLOW_LINKS) || !previous.containsKey(name)) continue;
			if (cleared || deletions.contains(name)) delete.put(name, previous.get(name));
			else if (previous.get(name).equals(Checksums.sha256(p))) files.put(name, previous.get(name));
		}
		final List<String> fs = new ArrayList<>(folders);
		final List<String> removeFolders = new ArrayList<>();
		for (final String f : previousFolders) {
			if (fs.contains(f)) continue;
			if (cleared) removeFolders.add(f);
			else if (Files.isDirectory(dir.resolve(f))) fs.add(f);
		}
		OutputCommit.commit(dir, moves, delete, folders, removeFolders, Json.write(manifest(files, fs)));
		staged.clear();
		close();
	}

	private Map<String, Object> manifest(final Map<String, Object> files, final List<String> fs) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("written_by", "overlap-lens " + command);
		m.put("files", files);
		m.put("folders", fs);
		return m;
	}

	/** Releases the lock (if held); staged files stay until {@link #failed} or the next run's recovery. */
	@Override
	public void close() {
		if (lock != null) lock.close();
		lock = null;
		prepared = false;
	}

	private static void deleteQuietly(final Path p) {
		try {
			Files.deleteIfExists(p);
		}
		catch (final IOException ignored) {
			// a dead run's staged file: the next run in the folder removes it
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
