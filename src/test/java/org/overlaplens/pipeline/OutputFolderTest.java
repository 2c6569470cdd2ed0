package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

class OutputFolderTest {

	@TempDir
	Path dir;

	static final List<String> NAMES = Arrays.asList("result.json", "sweep.csv");

	private void run(final String result, final boolean sweep) {
		final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
		f.removeEarlierOutputs();
		f.writeString("result.json", result);
		if (sweep) f.writeString("sweep.csv", "dx,dy\n");
		f.record();
	}

	private static String read(final Path p) throws Exception {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}

	@Test
	void replacesAndDeletesOnlyWhatTheManifestVouchesFor() throws Exception {
		run("{1}", true);
		run("{2}", false);
		assertEquals("{2}", read(dir.resolve("result.json")));
		assertFalse(Files.exists(dir.resolve("sweep.csv")), "an earlier run's sweep does not survive a run without one");
		// edited since: refused, unchanged
		Files.write(dir.resolve("result.json"), "{mine}".getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> run("{3}", false));
		assertTrue(e.getMessage().contains("result.json") && e.getMessage().contains("has changed"), e.getMessage());
		assertEquals("{mine}", read(dir.resolve("result.json")));
	}

	@Test
	void aFileNotInTheManifestIsRefusedAndNothingIsCreated() throws Exception {
		final Path sub = dir.resolve("new");
		Files.write(dir.resolve("file.txt"), new byte[] { 1 });
		assertThrows(OverlapLensException.class, () -> OutputFolder.open(dir.resolve("file.txt"), "fit", NAMES));
		Files.createDirectories(sub);
		Files.write(sub.resolve("sweep.csv"), "mine".getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> OutputFolder.open(sub, "estimate",
			NAMES));
		assertTrue(e.getMessage().contains("sweep.csv") && e.getMessage().contains("not written by an earlier estimate"));
		final String[] left = sub.toFile().list();
		assertEquals(1, left.length);
		// open() alone creates nothing
		OutputFolder.open(dir.resolve("absent"), "fit", NAMES);
		assertFalse(Files.exists(dir.resolve("absent")));
	}

	@Test
	void aGarbledManifestVouchesForNothing() throws Exception {
		run("{1}", false);
		Files.write(dir.resolve(OutputFolder.MANIFEST), "{not json".getBytes(StandardCharsets.UTF_8));
		assertThrows(OverlapLensException.class, () -> OutputFolder.open(dir, "fit", NAMES));
	}

	@Test
	void createdFoldersGoWhenEmpty() throws Exception {
		OutputFolder f = OutputFolder.open(dir, "estimate", NAMES);
		f.removeEarlierOutputs();
		Files.createDirectories(dir.resolve("trakem2.1/trakem2.mipmaps"));
		Files.createDirectories(dir.resolve("trakem2.2/trakem2.mipmaps"));
		Files.write(dir.resolve("trakem2.2/trakem2.mipmaps/tile.jpg"), new byte[] { 1 });
		f.createdFolder("trakem2.1/trakem2.mipmaps/");
		f.createdFolder("trakem2.2/trakem2.mipmaps/");
		f.record();
		f = OutputFolder.open(dir, "estimate", NAMES);
		f.removeEarlierOutputs();
		assertTrue(Files.exists(dir.resolve("trakem2.1")), "until the run succeeds");
		f.record();
		assertFalse(Files.exists(dir.resolve("trakem2.1")), "empty: removed");
		assertTrue(Files.exists(dir.resolve("trakem2.2/trakem2.mipmaps/tile.jpg")), "TrakEM2 filled it: kept");
	}

	@Test
	void aFailedRunLeavesTheEarlierOutputsAndSaysWhy() throws Exception {
		final List<String> names = Arrays.asList("result.json", "sweep.csv", "corrected.xml", "error.txt");
		OutputFolder f = OutputFolder.open(dir, "estimate", names);
		f.removeEarlierOutputs();
		f.writeString("result.json", "{old}");
		f.writeString("corrected.xml", "<old/>");
		f.record();
		final Map<String, String> before = hashes(dir);
		f = OutputFolder.open(dir, "estimate", names);
		f.removeEarlierOutputs();
		f.writeString("result.json", "{}");
		f.writeString("sweep.csv", "dx,dy\n");
		f.writeBytes("corrected.xml", new byte[] { 1 });
		final Path pending = dir.resolve(OutputCommit.stagedName("corrected.xml"));
		assertTrue(Files.exists(pending), "staged beside its place");
		final Path made = dir.resolve("trakem2.1/trakem2.mipmaps");
		Files.createDirectories(made);
		f.createdFolder("trakem2.1/trakem2.mipmaps/", Arrays.asList(dir.resolve("trakem2.1"), made));
		f.failed("estimate failed: no matches");
		assertEquals("{old}", read(dir.resolve("result.json")));
		assertEquals("<old/>", read(dir.resolve("corrected.xml")));
		assertFalse(Files.exists(dir.resolve("sweep.csv")), "this run's: gone");
		assertFalse(Files.exists(pending), "the staged corrected.xml");
		assertFalse(Files.exists(dir.resolve("trakem2.1")), "the folders it made");
		assertEquals("estimate failed: no matches\n", read(dir.resolve("error.txt")));
		final Map<String, String> after = hashes(dir);
		after.remove("error.txt");
		before.keySet().retainAll(after.keySet());
		for (final String n : Arrays.asList("result.json", "corrected.xml")) assertEquals(before.get(n), after.get(n), n);
		// the manifest vouches for what is left, so the next run may replace it
		f = OutputFolder.open(dir, "estimate", names);
		f.removeEarlierOutputs();
		f.writeString("result.json", "{new}");
		f.record();
		assertFalse(Files.exists(dir.resolve("error.txt")));
		assertFalse(Files.exists(dir.resolve("corrected.xml")), "not written by the new run");
		assertEquals("{new}", read(dir.resolve("result.json")));
	}

	@Test
	void nothingChangesBeforeTheRunSucceeds() throws Exception {
		run("{1}", true);
		final Map<String, String> before = hashes(dir);
		final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
		f.removeEarlierOutputs();
		f.writeString("result.json", "{2}");
		assertEquals(before, hashes(dir), "staged under other names only");
		f.record();
		assertEquals("{2}", read(dir.resolve("result.json")));
		assertFalse(Files.exists(dir.resolve("sweep.csv")));
		assertEquals(Arrays.asList(OutputFolder.MANIFEST, "result.json"), listing(dir),
			"no staged file or journal left");
	}

	/** A crash (kill -9) after the journal is written, at every step of the swap: the next run completes it. */
	@Test
	void aCrashDuringTheSwapIsCompletedByTheNextRun() throws Exception {
		for (int k = 0; k <= 2; k++) {
			final int at = k;
			run("{old}", true);
			final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
			f.removeEarlierOutputs();
			f.writeString("result.json", "{new}");
			f.writeString("sweep.csv", "dx,dy,new\n");
			OutputCommit.afterStep = step -> {
				if (step == at) throw new IllegalStateException("simulated crash at step " + at);
			};
			try {
				assertThrows(IllegalStateException.class, f::record);
			}
			finally {
				OutputCommit.afterStep = step -> {};
			}
			f.close(); // the process dies: the system releases its lock, nothing else happens
			assertTrue(Files.exists(dir.resolve(OutputCommit.JOURNAL)));
			// the next run's open completes the swap; no "has changed since" for files the last run staged
			OutputFolder.open(dir, "fit", NAMES).close();
			assertEquals("{new}", read(dir.resolve("result.json")), "step " + at);
			assertEquals("dx,dy,new\n", read(dir.resolve("sweep.csv")), "step " + at);
			assertEquals(Arrays.asList(OutputFolder.MANIFEST, "result.json", "sweep.csv"), listing(dir));
			run("{after}", false);
			assertEquals("{after}", read(dir.resolve("result.json")));
		}
	}

	/** A crash before the journal: the earlier outputs stay byte-identical, the staged files go on the next run. */
	@Test
	void aCrashBeforeTheSwapLeavesTheEarlierOutputs() throws Exception {
		run("{old}", true);
		final Map<String, String> before = hashes(dir);
		final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
		f.removeEarlierOutputs();
		f.writeString("result.json", "{new}");
		f.close(); // killed
		final Path staged = dir.resolve(OutputCommit.stagedName("result.json"));
		assertTrue(Files.exists(staged));
		assertEquals(before, hashes(dir));
		OutputFolder.open(dir, "fit", NAMES).close();
		assertFalse(Files.exists(staged), "removed by the next run");
		assertEquals(before, hashes(dir));
		run("{next}", false);
		assertEquals("{next}", read(dir.resolve("result.json")));
	}

	@Test
	void aSecondRunIntoTheFolderIsRefusedNamingItAndThePid() throws Exception {
		run("{1}", false);
		try (OutputFolder first = OutputFolder.open(dir, "estimate", NAMES)) {
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> OutputFolder.open(dir,
				"estimate", NAMES));
			assertEquals(dir + ": another overlap-lens run (pid " + ProcessHandle.current().pid() + ") is writing into " +
				"this folder; wait for it to end or choose another --out for this estimate", e.getMessage());
			// a folder that did not exist: locked once made
			final Path fresh = dir.resolve("fresh");
			final OutputFolder a = OutputFolder.open(fresh, "fit", NAMES), b = OutputFolder.open(fresh, "fit", NAMES);
			a.prepare();
			assertThrows(OverlapLensException.class, b::prepare);
			a.close();
			b.prepare();
			b.close();
		}
		// released: the next run goes ahead
		run("{2}", false);
	}

	/** A lock file left by a killed process (its pid in it, the system lock gone) is taken over. */
	@Test
	void aStaleLockIsTakenOver() throws Exception {
		run("{1}", false);
		final Process dead = new ProcessBuilder("true").start();
		dead.waitFor();
		Files.write(dir.resolve(OutputLock.NAME), (dead.pid() + "\n").getBytes(StandardCharsets.US_ASCII));
		run("{2}", false);
		assertEquals("{2}", read(dir.resolve("result.json")));
		assertFalse(Files.exists(dir.resolve(OutputLock.NAME)), "gone when nobody holds it");
	}

	/** SHA-256 of every file of {@code d} but the lock (its own state) and a run's staged files. */
	static Map<String, String> hashes(final Path d) throws Exception {
		final Map<String, String> m = new TreeMap<>();
		try (Stream<Path> s = Files.walk(d)) {
			for (final Path p : (Iterable<Path>) s::iterator)
				if (Files.isRegularFile(p) && !p.getFileName().toString().equals(OutputLock.NAME) && !p.getFileName()
					.toString().endsWith(".tmp")) m.put(d.relativize(p).toString(), Checksums.sha256(p));
		}
		return m;
	}

	private static List<String> listing(final Path d) throws Exception {
		try (Stream<Path> s = Files.list(d)) {
			return s.map(p -> p.getFileName().toString()).sorted().collect(Collectors.toList());
		}
	}

	@Test
	void anEncodedFileIsAnOutputOfThisRun() throws Exception {
		final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
		f.prepare();
		f.write("result.json", org.overlaplens.util.Encoder.utf8("{3}"));
		final Path t = dir.resolve(OutputCommit.stagedName("result.json"));
		assertTrue(Files.exists(t), "staged until the run succeeds");
		assertFalse(Files.exists(dir.resolve("result.json")));
		f.record();
		assertEquals("{3}", read(dir.resolve("result.json")));
		assertFalse(Files.exists(t));
		run("{4}", false);
		assertEquals("{4}", read(dir.resolve("result.json")), "vouched for: replaced");
	}

	@Test
	void anInputThatIsAnOutputIsRefusedBeforeTheFolderIsOpened() throws Exception {
		final Path project = dir.resolve("result.json");
		Files.write(project, new byte[] { 1 });
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> OutputFolder.refuseBeingAnOutput(
			project, dir, "estimate", NAMES));
		assertEquals(project + ": is result.json in the output folder " + dir + ", which estimate replaces; choose " +
			"another --out", e.getMessage());
		OutputFolder.refuseBeingAnOutput(project, dir.resolve("elsewhere"), "estimate", NAMES);
	}
}
