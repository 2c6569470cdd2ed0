package org.overlaplens.util;

import java.io.IOException;
import java.io.InputStream;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import java.util.Properties;

/**
 * Which build of OverlapLens is running: name, version and the git commit it was built from, for result.json's
 * {@code software}, {@code --version} and the report. They come from {@code software.properties}, which Maven
 * filters when it copies the resources (pom.xml): the version is the pom's, the commit the checkout's HEAD
 * (pom-scijava's buildnumber plugin; "UNKNOWN" when the build had no git, e.g. a source archive). A class
 * path that did not go through Maven (an IDE) leaves the placeholders unfiltered: version and commit read
 * "unknown" then, never a "${...}".
 */
public final class Software {

	/** What an unknown version or commit reads as. */
	public static final String UNKNOWN = "unknown";

	private static final String NAME = "OverlapLens";

	private static final Software RUNNING = read("software.properties");

	public final String name, version, commit;

	Software(final String name, final String version, final String commit) {
		this.name = name;
		this.version = version;
		this.commit = commit;
	}

	/** The build this class was loaded from. */
	public static Software running() {
		return RUNNING;
	}

	/** {@code {"name", "version", "commit"}} as result.json records it. */
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("name", name);
		m.put("version", version);
		m.put("commit", commit);
		return m;
	}

	/** One line, e.g. "OverlapLens 0.1.0 (commit 1a2b...)", the full commit: what --version prints. */
	public String describe() {
		return name + " " + version + " (commit " + commit + ")";
	}

	static Software read(final String resource) {
		final Properties p = new Properties();
		try (InputStream in = Software.class.getResourceAsStream(resource)) {
			if (in != null) p.load(in);
		}
		catch (final IOException e) {
			// a class path without the resource is a development build: unknown, not a failure
		}
		final String version = value(p.getProperty("version"));
		return new Software(NAME, version.equals(UNKNOWN) ? manifestVersion() : version, commit(p.getProperty(
			"commit")));
	}

	/** The jar manifest's Implementation-Version (the plugin jar has one), else unknown. */
	private static String manifestVersion() {
		final Package pkg = Software.class.getPackage();
		return value(pkg == null ? null : pkg.getImplementationVersion());
	}

	/** A filtered value, or unknown for a missing, empty or unfiltered one. */
	static String value(final String v) {
		if (v == null) return UNKNOWN;
		final String t = v.trim();
		return t.isEmpty() || t.contains("${") ? UNKNOWN : t;
	}

	/** A git commit (hex), or unknown (the buildnumber plugin writes UNKNOWN without git). */
	static String commit(final String v) {
		final String t = value(v).toLowerCase(Locale.ROOT);
		return t.matches("[0-9a-f]{7,64}") ? t : UNKNOWN;
	}
}
