package org.overlaplens.testmontage;

import java.nio.file.Paths;
import java.util.Locale;

/**
 * Renders one montage of the accuracy benchmark into a folder, for reproducing a run by hand:
 * {@code java -cp ... org.overlaplens.testmontage.RenderTestMontage CASE RENDERER TILE SEED DIR}, then
 * {@code overlap-lens estimate DIR/project.xml --out OUT}. Prints the true K and centre.
 */
public final class RenderTestMontage {

	private RenderTestMontage() {}

	public static void main(final String[] args) throws Exception {
		if (args.length != 5) {
			System.err.println("usage: RenderTestMontage CASE testmontage|synth TILE SEED DIR");
			System.exit(2);
		}
		final AccuracyCase c = AccuracyCase.valueOf(args[0].toUpperCase(Locale.ROOT).replace('-', '_'));
		final AccuracyCase.Renderer r = AccuracyCase.Renderer.valueOf(args[1].toUpperCase(Locale.ROOT));
		final AccuracyCase.Montage m = c.render(r, Integer.parseInt(args[2]), Long.parseLong(args[3]), EmTextures.best(),
			Paths.get(args[4]));
		System.out.printf(Locale.ROOT, "%s: K = %.6g, centre = (%.3f, %.3f)%n", m.project, m.k, m.centerX, m.centerY);
	}
}
