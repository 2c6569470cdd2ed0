package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeFalse;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

class AtomicFilesTest {

	@TempDir
	Path dir;

	@Test
	void temporariesNameTheTargetAndThisProcess() throws Exception {
		final Path t = AtomicFiles.temporary(dir.resolve("result.json"));
		assertEquals(".result.json.overlaplens-" + ProcessHandle.current().pid() + ".tmp", t.getFileName().toString());
		assertTrue(AtomicFiles.temporary(dir.resolve("result.json")).getFileName().toString().endsWith("-1.tmp"));
		assertEquals(ProcessHandle.current().pid(), AtomicFiles.pidOf(t.getFileName().toString()));
		assertEquals(-1, AtomicFiles.pidOf("result.json"));
		assertEquals(-1, AtomicFiles.pidOf(".x.overlaplens-abc.tmp"));
	}

	@Test
	void writeLeavesNoTemporary() throws Exception {
		AtomicFiles.writeString(dir.resolve("a.txt"), "x");
		try (Stream<Path> s = Files.list(dir)) {
			assertEquals(1, s.count());
		}
	}

	/** kill -9 leaves a temporary; the next run in the folder removes it, but not one of a live process. */
	@Test
	void staleTemporariesOfDeadRunsGo() throws Exception {
		final Process dead = new ProcessBuilder("true").start();
		dead.waitFor();
		final Process alive = new ProcessBuilder("sleep", "30").start();
		try {
			final Path stale = dir.resolve(".corrected.xml.overlaplens-" + dead.pid() + ".tmp");
			final Path live = dir.resolve(".corrected.xml.overlaplens-" + alive.pid() + "-2.tmp");
			final Path foreign = dir.resolve(".corrected.xml.tmp");
			for (final Path p : new Path[] { stale, live, foreign }) Files.write(p, new byte[] { 1 });
			assertEquals(1, AtomicFiles.removeStaleTemporaries(dir));
			assertFalse(Files.exists(stale));
			assertTrue(Files.exists(live));
			assertTrue(Files.exists(foreign), "not ours: stays");
		}
		finally {
			alive.destroy();
		}
	}

	@Test
	void sameFileSeesSpellingsAndLinks() throws Exception {
		final Path a = dir.resolve("a.tif");
		Files.write(a, new byte[] { 1 });
		assertTrue(AtomicFiles.sameFile(a, dir.resolve("../" + dir.getFileName() + "/./a.tif")));
		final Path link = dir.resolve("l.tif");
		Files.createSymbolicLink(link, a);
		assertTrue(AtomicFiles.sameFile(a, link));
		final Path linkedDir = dir.resolve("d");
		Files.createSymbolicLink(linkedDir, dir);
		assertTrue(AtomicFiles.sameFile(a, linkedDir.resolve("a.tif")));
		assertFalse(AtomicFiles.sameFile(a, dir.resolve("b.tif")));
	}

	@Test
	void refuseExistingUnlessForced() throws Exception {
		final Path f = dir.resolve("f.xml");
		AtomicFiles.refuseExisting(f, false);
		Files.write(f, new byte[] { 1 });
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> AtomicFiles.refuseExisting(f, false));
		assertTrue(e.getMessage().contains("exists already") && e.getMessage().contains("--force"));
		AtomicFiles.refuseExisting(f, true);
		assertThrows(OverlapLensException.class, () -> AtomicFiles.refuseExisting(dir, true));
	}
	/** issue 17: an output folder that cannot be made says why (a file in the way, no permission). */
	@Test
	void createFoldersSaysTheRealReason() throws Exception {
		final Path file = dir.resolve("a-file");
		Files.write(file, new byte[] { 1 });
		String e = assertThrows(OverlapLensException.class, () -> AtomicFiles.createFolders(file.resolve("x").resolve(
			"y"), "the output folder")).getMessage();
		assertTrue(e.contains(file + " exists and is not a folder"), e);
		e = assertThrows(OverlapLensException.class, () -> AtomicFiles.createFolders(file, "the output folder"))
			.getMessage();
		assertTrue(e.startsWith(file + ": cannot create the output folder: it exists and is not a folder"), e);
		AtomicFiles.createFolders(dir.resolve("new").resolve("deeper"), "the output folder");
		assertTrue(Files.isDirectory(dir.resolve("new").resolve("deeper")));
		// a file output: a folder in its place, or a file in the way of its folder, before any work
		e = assertThrows(OverlapLensException.class, () -> AtomicFiles.refuseExisting(dir, false)).getMessage();
		assertTrue(e.endsWith("is a folder; give a file name"), e);
		e = assertThrows(OverlapLensException.class, () -> AtomicFiles.refuseExisting(file.resolve("o.xml"), false))
			.getMessage();
		assertTrue(e.startsWith(file + ": cannot create the folder of o.xml: it exists and is not a folder"), e);
		assertFalse(Files.exists(dir.resolve("x")));
		AtomicFiles.refuseUncreatableFolder(dir.resolve("x").resolve("y"), "the output folder");
		assertFalse(Files.exists(dir.resolve("x")), "checking creates nothing");
		// and the folder of a file written into a path through a file says so too
		e = assertThrows(OverlapLensException.class, () -> AtomicFiles.writeString(file.resolve("out.txt"), "x"))
			.getMessage();
		assertTrue(e.contains("exists and is not a folder"), e);
	}

	@Test
	void createFoldersSaysPermissionDenied() throws Exception {
		final Path locked = Files.createDirectory(dir.resolve("locked"));
		assumeTrue(locked.toFile().setWritable(false, false), "cannot make a folder read-only here");
		try {
			// root may write anywhere: then there is nothing to refuse
			assumeFalse(Files.isWritable(locked), "running as a user who may write into read-only folders (root)");
			final String e = assertThrows(OverlapLensException.class, () -> AtomicFiles.createFolders(locked.resolve(
				"out"), "the output folder")).getMessage();
			assertTrue(e.contains("permission denied") && e.contains(locked.toString()), e);
		}
		finally {
			locked.toFile().setWritable(true, false);
		}
	}

	/** The missing folders are made and given back innermost last; removing them leaves what was there. */
	@Test
	void createMissingFoldersMakesOnlyTheMissingOnesAndTakesThemBack() throws Exception {
		final Path deep = dir.resolve("a/b/c");
		Files.createDirectories(dir.resolve("a"));
		final java.util.List<Path> made = AtomicFiles.createMissingFolders(deep, "the test folder");
		assertEquals(java.util.Arrays.asList(dir.resolve("a/b").toAbsolutePath(), deep.toAbsolutePath()), made);
		assertTrue(Files.isDirectory(deep));
		AtomicFiles.removeFolders(made);
		assertFalse(Files.exists(dir.resolve("a/b")));
		assertTrue(Files.isDirectory(dir.resolve("a")), "not made here: stays");
		assertTrue(AtomicFiles.createMissingFolders(null, "none").isEmpty());
		final Path file = dir.resolve("f");
		Files.write(file, new byte[] { 1 });
		final OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(OverlapLensException.class,
			() -> AtomicFiles.createMissingFolders(file.resolve("x"), "the corrected project's mipmaps folder"));
		assertTrue(e.getMessage().contains("cannot create the corrected project's mipmaps folder: "), e.getMessage());
	}
}
