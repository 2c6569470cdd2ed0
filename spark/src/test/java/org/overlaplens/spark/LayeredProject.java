package org.overlaplens.spark;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.overlaplens.pipeline.SynthPipeline;

/**
 * A multi-layer TrakEM2 project for the tests and the cluster scripts: a few synthetic 2x2 montages (different
 * seeds, one camera) rendered by SynthPipeline, their layers repeated to the number asked for (layer i shows
 * montage i mod distinct) at z = 0, 1, 2, ... with fresh oids, in one project beside the montages' folders.
 * {@code main(OUT, LAYERS, TILE, DISTINCT)} writes OUT/layers.xml and prints its path.
 */
final class LayeredProject {

	private LayeredProject() {}

	/** Two layers of two different montages (seeds 21, 22). */
	static Path make(final Path dir, final int tile) throws IOException {
		return make(dir, tile, 2, 2);
	}

	static Path make(final Path dir, final int tile, final int layers, final int distinct) throws IOException {
		final String[] layerXml = new String[distinct];
		String template = null;
		for (int m = 0; m < distinct; m++) {
			final String name = "m" + m;
			final Path folder = montage(dir.resolve(name), tile, 21 + m);
			final String xml = read(folder.resolve(SynthPipeline.PROJECT));
			if (template == null) template = xml;
			layerXml[m] = replaceAll(layerOf(xml), "file_path=\"([^\"]+)\"", x -> "file_path=\"" + name + "/" + x
				.group(1) + "\"");
		}
		final StringBuilder all = new StringBuilder();
		for (int i = 0; i < layers; i++) {
			final int shift = 1000 * i, z = i;
			// oids unique over the project: layer i's (layer and patches) 1000 i above the montage's own
			String layer = replaceAll(layerXml[i % distinct], "oid=\"(\\d+)\"", x -> "oid=\"" + (Integer.parseInt(x
				.group(1)) + shift) + "\"");
			layer = layer.replaceFirst("z=\"0\\.0\"", "z=\"" + z + ".0\"");
			all.append(i == 0 ? layer.trim() : "\n" + layer);
		}
		final int start = template.indexOf("<t2_layer oid");
		final int end = template.indexOf("</t2_layer>") + "</t2_layer>".length();
		final Path project = dir.resolve(layers == 2 && distinct == 2 ? "two-layers.xml" : "layers.xml");
		Files.write(project, (template.substring(0, start) + all + template.substring(end)).getBytes(
			StandardCharsets.UTF_8));
		return project;
	}

	/** Usage: LayeredProject OUT LAYERS TILE DISTINCT (the scripts' test data). */
	public static void main(final String[] args) throws IOException {
		System.out.println(make(Paths.get(args[0]), Integer.parseInt(args[2]), Integer.parseInt(args[1]), Integer
			.parseInt(args[3])).toAbsolutePath());
	}

	private static Path montage(final Path out, final int tile, final long seed) {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = out;
		s.tile = tile;
		s.offsetError = 3;
		s.seed = seed;
		s.threads = 2;
		SynthPipeline.run(s);
		return out;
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
