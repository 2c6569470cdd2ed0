package org.overlaplens.testmontage;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.stream.Stream;

/**
 * Benchmark (not a unit test), run by scripts/bench-accuracy.sh: over many seeds per {@link AccuracyCase}
 * and renderer, the real estimate command's errors of K and of the centre in units of its own standard
 * errors. rms z near 1 means the stated uncertainty is honest; much above 1, the result is off by more
 * than it admits.
 * <p>
 * Args: [seeds=20] [tile=1024] [cases=all|NAME,NAME] [renderers=both|testmontage|synth] [jobs=cores]
 */
public final class BenchAccuracy {

	private BenchAccuracy() {}

	public static void main(final String[] args) throws Exception {
		final int seeds = args.length > 0 ? Integer.parseInt(args[0]) : 20;
		final int tile = args.length > 1 ? Integer.parseInt(args[1]) : 1024;
		final List<AccuracyCase> cases = new ArrayList<>();
		if (args.length > 2 && !args[2].equals("all"))
			for (final String c : args[2].split(",")) cases.add(AccuracyCase.valueOf(c.trim().toUpperCase(Locale.ROOT).replace('-', '_')));
		else Collections.addAll(cases, AccuracyCase.values());
		final List<AccuracyCase.Renderer> renderers = new ArrayList<>();
		if (args.length > 3 && !args[3].equals("both"))
			renderers.add(AccuracyCase.Renderer.valueOf(args[3].trim().toUpperCase(Locale.ROOT)));
		else Collections.addAll(renderers, AccuracyCase.Renderer.values());
		final int jobs = args.length > 4 ? Integer.parseInt(args[4]) : Runtime.getRuntime().availableProcessors();

		final EmTextures textures = EmTextures.best();
		System.out.printf(Locale.ROOT, "# %d seeds, %d px tiles, texture of the test renderer: %s; estimate --threads 1, " +
			"%d at a time%n", seeds, tile, textures.real ? "ISBI 2012 ssTEM" : "procedural (../shared absent)", jobs);
		System.out.println("case,renderer,n_ok,n,rms_z_K,rms_z_centre,max_abs_z_K,max_abs_z_centre," +
			"max_abs_K_err_over_K,mean_se_K_over_K,failures");
		final Path work = Files.createTempDirectory("bench-accuracy");
		final ExecutorService pool = Executors.newFixedThreadPool(jobs);
		try {
			for (final AccuracyCase c : cases) for (final AccuracyCase.Renderer r : renderers) {
				if (!c.supports(r)) {
					System.out.printf(Locale.ROOT, "%s,%s,0,0,,,,,,,n/a (synth makes square tiles only)%n", name(c), name(r));
					continue;
				}
				final List<Future<Object>> runs = new ArrayList<>();
				for (int s = 1; s <= seeds; s++) {
					final long seed = s;
					runs.add(pool.submit(() -> one(c, r, tile, seed, textures, work.resolve(name(c) + "-" + name(r) + "-" +
						seed))));
				}
				final List<Scored> ok = new ArrayList<>();
				final List<String> failed = new ArrayList<>();
				for (final Future<Object> f : runs) {
					final Object o = f.get();
					if (o instanceof Scored) ok.add((Scored) o);
					else failed.add((String) o);
				}
				System.out.println(row(c, r, ok, failed, seeds));
				System.out.flush();
			}
		}
		finally {
			pool.shutdownNow();
			delete(work);
		}
	}

	/** One seed: a {@link Scored}, or the one-line reason it failed. */
	private static Object one(final AccuracyCase c, final AccuracyCase.Renderer r, final int tile, final long seed,
		final EmTextures textures, final Path dir) throws IOException
	{
		try {
			final AccuracyCase.Montage m = c.render(r, tile, seed, textures, dir.resolve("montage"));
			final Path out = dir.resolve("estimate");
			final Accuracy.Run run = Accuracy.estimate(m.project, out, 1);
			if (run.rc != 0) return "seed " + seed + ": " + run.err.trim().replace('\n', ' ');
			final Accuracy a = Accuracy.read(out.resolve("result.json"), m.k, m.centerX, m.centerY);
			return new Scored(a, m.referenceK);
		}
		finally {
			delete(dir);
		}
	}

	/** An Accuracy with the K that scales its relative error (the case's, or the report's for K = 0). */
	private static final class Scored {
		final Accuracy a;
		final double referenceK;

		Scored(final Accuracy a, final double referenceK) {
			this.a = a;
			this.referenceK = referenceK;
		}
	}

	private static String row(final AccuracyCase c, final AccuracyCase.Renderer r, final List<Scored> ok,
		final List<String> failed, final int n)
	{
		double zk2 = 0, zc2 = 0, maxZk = 0, maxZc = 0, maxRel = 0, se = 0;
		for (final Scored s : ok) {
			final Accuracy a = s.a;
			zk2 += a.zK() * a.zK();
			zc2 += a.zX() * a.zX() + a.zY() * a.zY();
			maxZk = Math.max(maxZk, Math.abs(a.zK()));
			maxZc = Math.max(maxZc, Math.max(Math.abs(a.zX()), Math.abs(a.zY())));
			maxRel = Math.max(maxRel, Math.abs(a.k - a.trueK) / Math.abs(s.referenceK));
			se += a.seK / Math.abs(s.referenceK);
		}
		final int m = ok.size();
		final String failures = failed.isEmpty() ? "" : "\"" + String.join(" | ", failed).replace('"', '\'') + "\"";
		if (m == 0) return String.format(Locale.ROOT, "%s,%s,0,%d,,,,,,,%s", name(c), name(r), n, failures);
		return String.format(Locale.ROOT, "%s,%s,%d,%d,%.2f,%.2f,%.2f,%.2f,%.4f,%.4f,%s", name(c), name(r), m, n, Math.sqrt(
			zk2 / m), Math.sqrt(zc2 / (2 * m)), maxZk, maxZc, maxRel, se / m, failures);
	}

	static String name(final Enum<?> e) {
		return e.name().toLowerCase(Locale.ROOT).replace('_', '-');
	}

	private static void delete(final Path dir) throws IOException {
		if (!Files.exists(dir)) return;
		try (Stream<Path> s = Files.walk(dir)) {
			for (final Path p : (Iterable<Path>) s.sorted(Comparator.reverseOrder())::iterator) Files.deleteIfExists(p);
		}
	}
}
