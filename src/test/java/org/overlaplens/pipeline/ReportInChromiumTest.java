package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/**
 * report.html of a real run opened in headless Chromium (issue 16): every image decodes, the page logs no
 * error, and the verdict is on it. A test-only copy of the page gets a script that checks the images and
 * collects errors after the load and writes its findings into the DOM that Chromium dumps; the page itself
 * has no scripts. The screenshot (top of the page) is kept as target/report-check/report.png. Skips when no
 * Chromium can be found (a user's machine); .ci/run installs the Debian package "chromium" when missing.
 */
class ReportInChromiumTest {

	/** Names tried on the PATH; OVERLAPLENS_CHROMIUM names another. */
	static final String[] BROWSERS = { "chromium", "chromium-browser", "google-chrome", "google-chrome-stable" };

	static final String CHECK = "<script>\n" +
		"window.__errors = [];\n" +
		"window.addEventListener('error', function (e) { window.__errors.push('error: ' + (e.message || (e.target && " +
		"e.target.tagName) || '?')); }, true);\n" +
		"(function () { var o = console.error; console.error = function () { window.__errors.push('console.error: ' + " +
		"Array.prototype.join.call(arguments, ' ')); o.apply(console, arguments); }; })();\n" +
		"window.addEventListener('load', function () {\n" +
		"  var imgs = document.images, bad = [];\n" +
		"  for (var i = 0; i < imgs.length; i++) if (!(imgs[i].complete && imgs[i].naturalWidth > 0)) bad.push(i);\n" +
		"  var v = document.getElementById('verdict'), p = document.createElement('pre');\n" +
		"  p.id = 'chromium-check';\n" +
		"  p.textContent = 'images=' + imgs.length + ';broken=' + bad.join(',') + ';errors=' + window.__errors.join('|') +\n" +
		"    ';verdict=' + (v ? v.innerText.replace(/\\s+/g, ' ') : '');\n" +
		"  document.body.appendChild(p);\n" +
		"});\n" +
		"</script>";

	@Test
	void theReportRendersInHeadlessChromium() throws Exception {
		final Path browser = browser();
		Assumptions.assumeTrue(browser != null, "no Chromium found (tried $OVERLAPLENS_CHROMIUM, " + String.join(", ",
			BROWSERS) + " on the PATH): skipping the browser check of report.html; install the Debian package " +
			"'chromium' to run it");
		final EstimateResult result = ReportFixture.run();
		final Path report = result.report().toAbsolutePath();
		final String html = new String(Files.readAllBytes(report), StandardCharsets.UTF_8);
		final Path dir = ReportFixture.DIR;
		final Path check = dir.resolve("report-check.html");
		Files.write(check, html.replaceFirst("<head>", "<head>" + Matcher.quoteReplacement(CHECK)).getBytes(
			StandardCharsets.UTF_8));

		final String[] dom = run(browser, dir, "--virtual-time-budget=15000", "--dump-dom", check.toUri().toString());
		final Matcher m = Pattern.compile("<pre id=\"chromium-check\">([^<]*)</pre>").matcher(dom[0]);
		assertTrue(m.find(), "the check script ran and reported; stderr: " + tail(dom[1]));
		final String found = m.group(1).replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">");
		final Map<String, String> f = fields(found);
		final int figures = result.figures().size();
		assertEquals(Integer.toString(figures), f.get("images"), "every figure is on the page: " + found);
		assertEquals("", f.get("broken"), "every image decodes: " + found);
		assertEquals("", f.get("errors"), "no error on the console: " + found);
		final String decision = String.valueOf(((Map<?, ?>) result.resultJson().get("verdict")).get("decision"));
		assertTrue(f.get("verdict").startsWith("Verdict: " + decision + " "), "the verdict is on the page: " + found);
		for (final String line : dom[1].split("\n"))
			assertTrue(!line.contains(":CONSOLE(") || !line.contains("ERROR"), "console error: " + line);

		final Path shot = dir.resolve("report.png");
		Files.deleteIfExists(shot);
		final String[] s = run(browser, dir, "--hide-scrollbars", "--window-size=1200,2400", "--screenshot=" + shot,
			report.toUri().toString());
		assertTrue(Files.isRegularFile(shot), "screenshot written; stderr: " + tail(s[1]));
		final BufferedImage img = ImageIO.read(shot.toFile());
		assertNotNull(img, "the screenshot is a PNG");
		assertEquals(1200, img.getWidth());
	}

	/** stdout and stderr of one headless run (no sandbox: CI runs as root), at most 2 minutes. */
	private static String[] run(final Path browser, final Path dir, final String... args) throws IOException,
		InterruptedException
	{
		final List<String> cmd = new ArrayList<>(Arrays.asList(browser.toString(), "--headless", "--no-sandbox",
			"--disable-gpu", "--no-first-run", "--disable-dev-shm-usage", "--enable-logging=stderr", "--v=0",
			"--user-data-dir=" + dir.resolve("chromium-profile")));
		cmd.addAll(Arrays.asList(args));
		final Path out = dir.resolve("chromium.out"), err = dir.resolve("chromium.err");
		final Process p = new ProcessBuilder(cmd).redirectOutput(out.toFile()).redirectError(err.toFile()).start();
		if (!p.waitFor(120, TimeUnit.SECONDS)) {
			p.destroyForcibly();
			throw new AssertionError("Chromium did not finish in 120 s: " + cmd);
		}
		return new String[] { new String(Files.readAllBytes(out), StandardCharsets.UTF_8), new String(Files.readAllBytes(
			err), StandardCharsets.UTF_8) };
	}

	static Path browser() {
		final String named = System.getenv("OVERLAPLENS_CHROMIUM");
		if (named != null && !named.isEmpty() && Files.isExecutable(Paths.get(named))) return Paths.get(named);
		final String path = System.getenv("PATH");
		if (path == null) return null;
		for (final String name : BROWSERS)
			for (final String d : path.split(File.pathSeparator)) {
				if (d.isEmpty()) continue;
				final Path p = Paths.get(d, name);
				if (Files.isRegularFile(p) && Files.isExecutable(p)) return p;
			}
		return null;
	}

	private static Map<String, String> fields(final String s) {
		final Map<String, String> m = new java.util.LinkedHashMap<>();
		// verdict last: its text may hold ';'
		final int v = s.indexOf(";verdict=");
		for (final String kv : (v < 0 ? s : s.substring(0, v)).split(";")) {
			final int e = kv.indexOf('=');
			if (e > 0) m.put(kv.substring(0, e), kv.substring(e + 1));
		}
		m.put("verdict", v < 0 ? "" : s.substring(v + ";verdict=".length()));
		return m;
	}

	private static String tail(final String s) {
		return s.length() > 2000 ? s.substring(s.length() - 2000) : s;
	}
}
