package org.overlaplens.fiji;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.scijava.Context;
import org.scijava.console.ConsoleService;
import org.scijava.event.EventHandler;
import org.scijava.event.EventService;
import org.scijava.service.Service;
import org.scijava.task.event.TaskEvent;

/**
 * The main class of {@link ImageJMacroTest}'s child JVM: ImageJ 1.x patched by ImageJ2's legacy layer (the jars
 * of ../shared/imagej-legacy, on this JVM's class path only), as Fiji starts it. The legacy layer is reached by
 * reflection, so this build compiles without it; no {@code ij.*} class may load before the patcher ran, so
 * this class names none ({@link Steps} does, and loads later).
 * <p>
 * {@code -batch FILE ARG} and {@code -macro FILE ARG} go to ImageJ2's console service, as from Fiji's launcher
 * ({@code -batch} exits the JVM). {@code steps STEPS RESULTS} runs the lines of STEPS ({@code name TAB kind TAB
 * arg TAB arg}) in one ImageJ and writes {@code name TAB outcome} lines to RESULTS.
 */
public final class ImageJMacroDriver {

	static {
		try {
			Class.forName("net.imagej.patcher.LegacyInjector").getMethod("preinit").invoke(null);
		}
		catch (final ReflectiveOperationException e) {
			throw new ExceptionInInitializerError(e);
		}
	}

	private ImageJMacroDriver() {}

	@SuppressWarnings({ "unchecked", "rawtypes" })
	public static void main(final String[] args) throws Exception {
		final Context context = new Context();
		final Class legacy = Class.forName("net.imagej.legacy.LegacyService");
		if (context.getService((Class<? extends Service>) legacy) == null) throw new IllegalStateException(
			"no LegacyService in the context");
		if (args[0].startsWith("-")) {
			context.service(ConsoleService.class).processArgs(args);
			System.out.println("driver: processArgs returned");
			context.dispose();
			System.exit(0);
		}
		Steps.run(context, Paths.get(args[1]), Paths.get(args[2]));
		context.dispose();
		System.exit(0);
	}

	/** Cancels the next Overlap Lens task as soon as it starts, as Fiji's task list would. */
	public static final class CancelNext {

		private boolean done;

		@EventHandler
		public synchronized void onEvent(final TaskEvent e) {
			if (done || !e.getTask().getName().startsWith("Overlap Lens")) return;
			done = true;
			e.getTask().cancel("cancelled from the task list");
		}
	}

	static final class Steps {

		/** Held here: the event service keeps its subscribers weakly. */
		private static final List<Object> SUBSCRIBERS = new ArrayList<>();

		static void run(final Context context, final Path steps, final Path results) throws Exception {
			final List<String> out = new ArrayList<>();
			for (final String line : Files.readAllLines(steps, StandardCharsets.UTF_8)) {
				if (line.trim().isEmpty()) continue;
				final String[] f = line.split("\t", -1);
				final String name = f[0], kind = f[1];
				System.err.println("driver: step " + name);
				String outcome;
				switch (kind) {
					case "commands":
						final StringBuilder s = new StringBuilder();
						for (final Map.Entry<?, ?> c : ((Map<?, ?>) ij.Menus.getCommands()).entrySet())
							if (String.valueOf(c.getValue()).contains("org.overlaplens")) s.append(c.getKey()).append(" -> ")
								.append(c.getValue()).append(";");
						outcome = s.toString();
						break;
					case "runMacro":
						outcome = ij.IJ.runMacro(new String(Files.readAllBytes(Paths.get(f[2])), StandardCharsets.UTF_8));
						break;
					case "runMacroFile":
						outcome = ij.IJ.runMacroFile(f[2], f[3]);
						break;
					case "cancelNext":
						final CancelNext c = new CancelNext();
						SUBSCRIBERS.add(c);
						context.service(EventService.class).subscribe(c);
						outcome = "subscribed";
						break;
					default:
						context.service(ConsoleService.class).processArgs(kind, f[2], f[3]);
						outcome = "processArgs returned";
				}
				out.add(name + "\t" + outcome);
				Files.write(results, out, StandardCharsets.UTF_8);
			}
		}
	}
}
