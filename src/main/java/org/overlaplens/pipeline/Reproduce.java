package org.overlaplens.pipeline;

import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;

/**
 * report.html's "Reproduce" line from the run's command line: for the command line, every path made absolute
 * and the jar that exists (the running one, or target/overlap-lens.jar beside the classes), quoted for a
 * POSIX shell; for Fiji, the macro line as it is, to paste into the macro editor.
 */
final class Reproduce {

	/** The jar name the command line records (cli.EstimateCommand, DemoPipeline). */
	static final String JAR = "overlap-lens.jar";

	final String how, line;

	private Reproduce(final String how, final String line) {
		this.how = how;
		this.line = line;
	}

	static Reproduce of(final List<String> commandLine) {
		if (commandLine == null || commandLine.isEmpty()) return new Reproduce("The run did not record its command " +
			"line.", "");
		if (commandLine.size() == 1 && commandLine.get(0).startsWith("run(")) return new Reproduce("In Fiji: paste " +
			"this line into the macro editor (Plugins > New > Macro) and run it.", commandLine.get(0));
		final List<String> out = new ArrayList<>();
		final Path jar = runningJar();
		for (int i = 0; i < commandLine.size(); i++) {
			final String a = commandLine.get(i);
			if (i == 2 && a.equals(JAR) && commandLine.get(0).equals("java") && commandLine.get(1).equals("-jar")) {
				out.add(jar != null ? jar.toString() : a);
				continue;
			}
			out.add(absolute(a));
		}
		final List<String> quoted = new ArrayList<>();
		for (final String a : out) quoted.add(quote(a));
		return new Reproduce(jar != null ? "From a shell (paths are absolute, so it runs from any folder):" :
			"From a shell (paths are absolute; " + JAR + " is built by mvn package as target/" + JAR + "):", String
				.join(" ", quoted));
	}

	/** An argument that names an existing file or folder, made absolute ("--out=d" form too); others as given. */
	static String absolute(final String a) {
		final int eq = a.indexOf('=');
		if (a.startsWith("--") && eq > 0) return a.substring(0, eq + 1) + absolute(a.substring(eq + 1));
		if (a.isEmpty() || a.startsWith("-")) return a;
		try {
			final Path p = Paths.get(a);
			return !p.isAbsolute() && Files.exists(p) ? p.toAbsolutePath().normalize().toString() : a;
		}
		catch (final java.nio.file.InvalidPathException e) {
			return a;
		}
	}

	/** The runnable jar this code runs from, or target/overlap-lens.jar beside target/classes; null if neither. */
	static Path runningJar() {
		try {
			final java.security.CodeSource src = Reproduce.class.getProtectionDomain().getCodeSource();
			if (src == null) return null;
			final Path p = Paths.get(src.getLocation().toURI()).toAbsolutePath();
			if (Files.isRegularFile(p) && p.getFileName().toString().equals(JAR)) return p;
			final Path beside = p.getParent() == null ? null : p.getParent().resolve(JAR);
			return beside != null && Files.isDirectory(p) && Files.isRegularFile(beside) ? beside : null;
		}
		catch (final URISyntaxException | SecurityException | IllegalArgumentException e) {
			return null;
		}
	}

	static String quote(final String a) {
		return a.matches("[A-Za-z0-9_./:=,+-]+") ? a : "'" + a.replace("'", "'\\''") + "'";
	}
}
