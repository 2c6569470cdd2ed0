package org.overlaplens.trakem2real;

import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import groovy.lang.Binding;
import groovy.lang.GroovyShell;

/**
 * Runs a Groovy script as Fiji's script engine would: its SciJava {@code #@ Type (...) name} parameter lines are
 * read, filled with values of their declared types and blanked before Groovy compiles the text (SciJava's script
 * processors do the same, keeping the line numbers; to Groovy itself a {@code #@} line is a syntax error), and the
 * script's own code runs unchanged. Every declared parameter needs a value and no other name may be given,
 * so a renamed parameter fails the test instead of running with a default. Called from the drivers in the child
 * JVM (compiled against Groovy only; TrakEM2 is on the class path there).
 */
public final class FijiScript {

	private FijiScript() {}

	private static final Pattern PARAMETER = Pattern.compile("^#@\\s*(\\w+)\\s*(\\(.*\\))?\\s*(\\w+)\\s*$");

	/** The declared parameters, name to type, in order. */
	public static Map<String, String> parameters(final File script) throws IOException {
		final Map<String, String> declared = new LinkedHashMap<>();
		for (final String line : Files.readAllLines(script.toPath(), StandardCharsets.UTF_8)) {
			if (!line.startsWith("#@")) continue;
			final Matcher m = PARAMETER.matcher(line.trim());
			if (!m.matches()) throw new IllegalArgumentException(script + ": cannot read the parameter line " + line);
			declared.put(m.group(3), m.group(1));
		}
		return declared;
	}

	/** Runs {@code script} with {@code values} (text, converted to each parameter's type); returns its value. */
	public static Object run(final File script, final Map<String, ?> values) throws IOException {
		final Map<String, String> declared = parameters(script);
		for (final String name : values.keySet())
			if (!declared.containsKey(name)) throw new IllegalArgumentException(script + " has no parameter " + name);
		final Binding binding = new Binding();
		for (final Map.Entry<String, String> p : declared.entrySet()) {
			if (!values.containsKey(p.getKey())) throw new IllegalArgumentException("no value for " + p.getKey());
			binding.setVariable(p.getKey(), convert(p.getValue(), String.valueOf(values.get(p.getKey()))));
		}
		final StringBuilder code = new StringBuilder();
		for (final String line : Files.readAllLines(script.toPath(), StandardCharsets.UTF_8))
			code.append(line.startsWith("#@") ? "" : line).append('\n');
		final GroovyShell shell = new GroovyShell(Thread.currentThread().getContextClassLoader(), binding);
		return shell.evaluate(code.toString(), script.getName());
	}

	private static Object convert(final String type, final String text) {
		switch (type) {
			case "File":
				return new File(text);
			case "String":
				return text;
			case "Boolean":
			case "boolean":
				if (!text.equals("true") && !text.equals("false")) throw new IllegalArgumentException("not a Boolean: " + text);
				return Boolean.valueOf(text);
			case "Integer":
			case "int":
				return Integer.valueOf(text);
			case "Double":
			case "double":
				return Double.valueOf(text);
			default:
				throw new IllegalArgumentException("a parameter of type " + type + " (not bound by these tests)");
		}
	}
}
