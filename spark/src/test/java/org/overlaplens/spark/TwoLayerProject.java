package org.overlaplens.spark;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.overlaplens.pipeline.SynthPipeline;

/**
 * A small 2-layer TrakEM2 project for the tests: two synthetic 2x2 montages (different seeds, one camera)
 * rendered by SynthPipeline, the second one's layer moved to z = 1 with fresh oids and added to the first
 * one's project.
 */
final class TwoLayerProject {

	private TwoLayerProject() {}

	static Path make(final Path dir, final int tile) throws IOException {
		final Path a = montage(dir.resolve("a"), tile, 21), b = montage(dir.resolve("b"), tile, 22);
		final String xa = read(a.resolve(SynthPipeline.PROJECT)), xb = read(b.resolve(SynthPipeline.PROJECT));
		String layer = layerOf(xb);
		// oids unique over the project: the second layer's (layer and patches) far above the first's
		layer = replaceAll(layer, "oid=\"(\\d+)\"", m -> "oid=\"" + (Integer.parseInt(m.group(1)) + 1000) + "\"");
		layer = layer.replaceFirst("z=\"0\\.0\"", "z=\"1.0\"");
		layer = replaceAll(layer, "file_path=\"([^\"]+)\"", m -> "file_path=\"../b/" + m.group(1) + "\"");
		final int end = xa.indexOf("</t2_layer>") + "</t2_layer>".length();
		final String both = xa.substring(0, end) + "\n" + layer + xa.substring(end);
		final Path project = a.resolve("two-layers.xml");
		Files.write(project, both.getBytes(StandardCharsets.UTF_8));
		return project;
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
