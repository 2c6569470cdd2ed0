package org.overlaplens.testmontage;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.cli.Main;
import org.overlaplens.util.Json;

/**
 * Runs the real {@code estimate} command on a montage and scores its result.json against the truth: the
 * errors of K and of the centre in units of the standard errors that result.json states (z-scores; an
 * honest estimator at the Cramer-Rao bound gives rms z near 1).
 */
final class Accuracy {

	/** Exit status and what the command printed. */
	static final class Run {
		final int rc;
		final String out, err;

		Run(final int rc, final String out, final String err) {
			this.rc = rc;
			this.out = out;
			this.err = err;
		}
	}

	final double k, seK, xc, yc, seX, seY;
	final double trueK, trueX, trueY;

	private Accuracy(final double k, final double seK, final double xc, final double yc, final double seX,
		final double seY, final double trueK, final double trueX, final double trueY)
	{
		this.k = k;
		this.seK = seK;
		this.xc = xc;
		this.yc = yc;
		this.seX = seX;
		this.seY = seY;
		this.trueK = trueK;
		this.trueX = trueX;
		this.trueY = trueY;
	}

	double zK() {
		return (k - trueK) / seK;
	}

	double zX() {
		return (xc - trueX) / seX;
	}

	double zY() {
		return (yc - trueY) / seY;
	}

	/** {@code estimate PROJECT --out DIR --threads N [extra...]} through the command line's entry point. */
	static Run estimate(final Path project, final Path out, final int threads, final String... extra) {
		final List<String> args = new ArrayList<>(Arrays.asList("estimate", project.toString(), "--out", out.toString(),
			"--threads", Integer.toString(threads)));
		args.addAll(Arrays.asList(extra));
		final StringWriter o = new StringWriter(), e = new StringWriter();
		final int rc = Main.run(args.toArray(new String[0]), new PrintWriter(o, true), new PrintWriter(e, true));
		return new Run(rc, o.toString(), e.toString());
	}

	/** Reads DIR/result.json's model and standard errors. */
	static Accuracy read(final Path resultJson, final double trueK, final double trueX, final double trueY)
		throws IOException
	{
		final Map<?, ?> json;
		try {
			json = (Map<?, ?>) Json.parse(new String(Files.readAllBytes(resultJson), StandardCharsets.UTF_8));
		}
		catch (final Json.ParseException e) {
			throw new IOException(resultJson + ": " + e.getMessage(), e);
		}
		final Map<?, ?> model = (Map<?, ?>) json.get("model");
		if (!"division".equals(model.get("type"))) throw new IllegalStateException("model is " + model.get("type"));
		final Map<?, ?> se = (Map<?, ?>) model.get("standard_error");
		final List<?> c = (List<?>) model.get("center"), sc = (List<?>) se.get("center");
		return new Accuracy(num(model.get("K")), num(se.get("K")), num(c.get(0)), num(c.get(1)), num(sc.get(0)), num(sc
			.get(1)), trueK, trueX, trueY);
	}

	private static double num(final Object o) {
		return ((Number) o).doubleValue();
	}

	@Override
	public String toString() {
		return String.format(Locale.ROOT, "K %.5g +- %.2g (true %.5g, z %.2f), centre (%.1f +- %.1f, %.1f +- %.1f) " +
			"(true %.1f, %.1f; z %.2f, %.2f)", k, seK, trueK, zK(), xc, seX, yc, seY, trueX, trueY, zX(), zY());
	}
}
