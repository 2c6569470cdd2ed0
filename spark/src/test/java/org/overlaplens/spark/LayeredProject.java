package org.overlaplens.spark;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.SortedSet;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.overlaplens.pipeline.SynthPipeline;

/**
 * A multi-layer TrakEM2 project for the tests and the cluster scripts: a few synthetic 2x2 montages (different
 * seeds, one camera) rendered by SynthPipeline, their layers repeated to the number asked for (layer i shows
 * montage i mod distinct) at z = 0, 1, 2, ... with fresh oids, in one project beside the montages' folders.
 * Layers named as changed show the same specimens through another lens ({@link #CHANGED_K}, {@link
 * #CHANGED_SHIFT}: a camera refocused or moved mid-dataset), which estimate --all-layers should flag.
 * {@code main(OUT, LAYERS, TILE, DISTINCT [CHANGED])} writes OUT/layers.xml (and OUT/changed_layers.txt,
 * their z one per line) and prints its path; CHANGED is a list of z such as {@code 48-50} or {@code 3,7}.
 */
final class LayeredProject {

	/** The changed layers' lens: K times this and the centre this many px to the right of the others'. */
	static final double CHANGED_K = 1.5, CHANGED_SHIFT = 60;

	/** The file beside the project that names the changed layers' z, one per line (empty when none). */
	static final String CHANGED_LIST = "changed_layers.txt";

	private LayeredProject() {}

	/** Two layers of two different montages (seeds 21, 22). */
	static Path make(final Path dir, final int tile) throws IOException {
		return make(dir, tile, 2, 2);
	}

	static Path make(final Path dir, final int tile, final int layers, final int distinct) throws IOException {
		return make(dir, tile, layers, distinct, new TreeSet<>());
	}

	/** As above, the layers at z in {@code changed} rendered with the changed lens. */
	static Path make(final Path dir, final int tile, final int layers, final int distinct, final SortedSet<Integer> changed)
		throws IOException
	{
		final String[] layerXml = new String[distinct];
		// the changed lens over the same specimens (as many montages as there are changed layers, at most distinct)
		final String[] changedXml = new String[Math.min(distinct, changed.size())];
		String template = null;
		for (int m = 0; m < distinct; m++) {
			final String name = "m" + m;
			final String xml = read(montage(dir.resolve(name), tile, 21 + m, false).resolve(SynthPipeline.PROJECT));
			if (template == null) template = xml;
			layerXml[m] = inFolder(layerOf(xml), name);
		}
		for (int m = 0; m < changedXml.length; m++) {
			final String name = "c" + m;
			changedXml[m] = inFolder(layerOf(read(montage(dir.resolve(name), tile, 21 + m, true).resolve(
				SynthPipeline.PROJECT))), name);
		}
		final StringBuilder all = new StringBuilder();
		for (int i = 0; i < layers; i++) {
			final int shift = 1000 * i, z = i;
			// oids unique over the project: layer i's (layer and patches) 1000 i above the montage's own
			final String of = changed.contains(z) ? changedXml[i % changedXml.length] : layerXml[i % distinct];
			String layer = replaceAll(of, "oid=\"(\\d+)\"", x -> "oid=\"" + (Integer.parseInt(x
				.group(1)) + shift) + "\"");
			layer = layer.replaceFirst("z=\"0\\.0\"", "z=\"" + z + ".0\"");
			all.append(i == 0 ? layer.trim() : "\n" + layer);
		}
		final int start = template.indexOf("<t2_layer oid");
		final int end = template.indexOf("</t2_layer>") + "</t2_layer>".length();
		final Path project = dir.resolve(layers == 2 && distinct == 2 ? "two-layers.xml" : "layers.xml");
		Files.write(project, (template.substring(0, start) + all + template.substring(end)).getBytes(
			StandardCharsets.UTF_8));
		final StringBuilder list = new StringBuilder();
		for (final int z : changed) if (z < layers) list.append(z).append('\n');
		Files.write(dir.resolve(CHANGED_LIST), list.toString().getBytes(StandardCharsets.UTF_8));
		return project;
	}

	/** Usage: LayeredProject OUT LAYERS TILE DISTINCT [CHANGED] (the scripts' test data). */
	public static void main(final String[] args) throws IOException {
		System.out.println(make(Paths.get(args[0]), Integer.parseInt(args[2]), Integer.parseInt(args[1]), Integer
			.parseInt(args[3]), zs(args.length > 4 ? args[4] : "")).toAbsolutePath());
	}

	/** "48-50,7" as {7, 48, 49, 50}. */
	static SortedSet<Integer> zs(final String list) {
		final SortedSet<Integer> z = new TreeSet<>();
		for (final String part : list.split(",")) {
			if (part.trim().isEmpty()) continue;
			final String[] ab = part.trim().split("-");
			final int a = Integer.parseInt(ab[0]), b = ab.length > 1 ? Integer.parseInt(ab[1]) : a;
			for (int i = a; i <= b; i++) z.add(i);
		}
		return z;
	}

	private static Path montage(final Path out, final int tile, final long seed, final boolean changedLens) {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = out;
		s.tile = tile;
		s.offsetError = 3;
		s.seed = seed;
		s.threads = 2;
		if (changedLens) {
			s.k = CHANGED_K * SynthPipeline.defaultK(tile);
			s.center = new double[] { SynthPipeline.CENTER_X * tile + CHANGED_SHIFT, SynthPipeline.CENTER_Y * tile };
		}
		SynthPipeline.run(s);
		return out;
	}

	private static String inFolder(final String layerXml, final String folder) {
		return replaceAll(layerXml, "file_path=\"([^\"]+)\"", x -> "file_path=\"" + folder + "/" + x.group(1) + "\"");
	}

	private static String layerOf(final String xml) {
		final int start = xml.indexOf("<t2_layer oid");
		final int end = xml.indexOf("</t2_layer>") + "</t2_layer>".length();
		if (start < 0 || end < start) throw new IllegalStateException("no t2_layer in the synthetic project");
		return "\t\t" + xml.substring(start, end);
	}

	private interface Replacement {
		String of(Matcher m);
	}

	private static String replaceAll(final String s, final String regex, final Replacement r) {
		final Matcher m = Pattern.compile(regex).matcher(s);
		final StringBuffer sb = new StringBuffer();
		while (m.find()) m.appendReplacement(sb, Matcher.quoteReplacement(r.of(m)));
		m.appendTail(sb);
		return sb.toString();
	}

	private static String read(final Path p) throws IOException {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}
}
