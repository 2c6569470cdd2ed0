package org.overlaplens.pipeline;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A multi-layer TrakEM2 project for the tests of estimate --all-layers: one synthetic 2x2 montage per layer
 * (synth, its own seed), at z = 0, 1, 2, ... with oids made unique (layer i's 1000 i above the montage's own), in
 * one project beside the montages' folders. A layer may show its specimen through another lens (K times
 * {@link #CHANGED_K}, the centre {@link #CHANGED_SHIFT} px to the right: a camera refocused or moved).
 */
final class LayeredMontage {

	static final double CHANGED_K = 1.5, CHANGED_SHIFT = 60;

	private LayeredMontage() {}

	/**
	 * @param seeds one montage per layer, its synth seed
	 * @param changed per layer: whether it has the changed lens (null: none has)
	 */
	static Path make(final Path dir, final String name, final int tile, final long[] seeds, final boolean[] changed)
		throws IOException
	{
		String template = null;
		final StringBuilder all = new StringBuilder();
		for (int i = 0; i < seeds.length; i++) {
			final boolean other = changed != null && changed[i];
			final String folder = "m" + seeds[i] + (other ? "c" : "");
			final Path montage = dir.resolve(folder);
			if (!Files.exists(montage.resolve(SynthPipeline.PROJECT))) render(montage, tile, seeds[i], other);
			final String xml = new String(Files.readAllBytes(montage.resolve(SynthPipeline.PROJECT)),
				StandardCharsets.UTF_8);
			if (template == null) template = xml;
			final int start = xml.indexOf("<t2_layer oid"), end = xml.indexOf("</t2_layer>") + "</t2_layer>".length();
			final int shift = 1000 * i;
			String layer = replaceAll(xml.substring(start, end), "oid=\"(\\d+)\"", m -> "oid=\"" + (Integer.parseInt(m
				.group(1)) + shift) + "\"");
			layer = replaceAll(layer, "file_path=\"([^\"]+)\"", m -> "file_path=\"" + folder + "/" + m.group(1) + "\"");
			layer = layer.replaceFirst("z=\"0\\.0\"", "z=\"" + i + ".0\"");
			all.append(i == 0 ? layer : "\n\t\t" + layer);
		}
		final int start = template.indexOf("<t2_layer oid"), end = template.indexOf("</t2_layer>") + "</t2_layer>"
			.length();
		final Path project = dir.resolve(name);
		Files.write(project, (template.substring(0, start) + all + template.substring(end)).getBytes(
			StandardCharsets.UTF_8));
		return project;
	}

	private static void render(final Path out, final int tile, final long seed, final boolean changedLens) {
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
}
