package org.overlaplens.fiji;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.lang.reflect.Field;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.pipeline.Progress;
import org.scijava.app.StatusService;
import org.scijava.command.ContextCommand;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.task.Task;
import org.scijava.task.TaskService;
import org.scijava.ui.UIService;

/**
 * What the Overlap Lens Fiji commands share: progress to Fiji's status bar, progress bar and log, a task that
 * Fiji's task list can cancel (as can Esc in ImageJ's window), user errors as a cancel reason (one line,
 * naming the parameter as this command calls it) instead of an exception dialog, and - when not headless -
 * figures as image windows and tables as results tables.
 * <p>
 * A cancel ({@link #cancel}, from the task list, Esc or a caller holding the module) is seen by the pipeline
 * through {@link Progress#cancelled()} between stages and inside the SIFT and fit loops; the run then ends
 * as a failed one (no result.json, no corrected.xml) and the command is left cancelled.
 * <p>
 * Called by an ImageJ macro, a failed or cancelled run also stops that macro and makes a {@code -batch}
 * Fiji exit non-zero ({@link MacroAbort}); an option of the macro that names no parameter is refused.
 */
public abstract class OverlapLensCommand extends ContextCommand {

	@Parameter
	private StatusService status;

	@Parameter
	private LogService log;

	@Parameter(required = false)
	private UIService ui;

	@Parameter(required = false)
	private TaskService tasks;

	private Task task;
	/** Set by {@link #cancel}; read by the pipeline's worker threads, hence volatile. */
	private volatile boolean stopRequested;

	protected abstract void execute();

	/** The name of the command's task in Fiji's task list. */
	protected abstract String title();

	@Override
	public final void run() {
		task = tasks == null ? null : tasks.createTask("Overlap Lens: " + title());
		if (task != null) {
			task.setCancelCallBack(() -> cancel("cancelled by the user"));
			task.start();
		}
		if (!headless()) ij.IJ.resetEscape();
		try {
			final String macroOptions = MacroAbort.macroOptions();
			if (macroOptions != null) MacroAbort.checkKeys(macroOptions, macroKeys());
			execute();
		}
		catch (final OverlapLensException e) {
			final String message = OptionNames.asParameters(e.getMessage(), parameterNames());
			log.error("Overlap Lens: " + message);
			status.showStatus("Overlap Lens: " + message);
			cancel(message);
			if (e.kind() == OverlapLensException.Kind.BAD_OPTION) forgetRefusedValue(message);
			MacroAbort.abortCallingMacro(message, headless());
		}
		catch (final RuntimeException | Error e) {
			// a bug or out of memory: the stack trace follows (ImageJ prints it), but the macro must stop too
			MacroAbort.abortCallingMacro("failed: " + e, headless());
			throw e;
		}
		finally {
			if (task != null) task.finish();
		}
	}

	@Override
	public void cancel(final String reason) {
		stopRequested = true;
		super.cancel(reason);
	}

	protected LogService log() {
		return log;
	}

	/** Stage lines to the status bar and log; steps also move the progress bar and the task's count. */
	protected Progress progress() {
		final long start = System.nanoTime();
		return new Progress() {

			@Override
			public void stage(final String stage, final String message) {
				if ("warning".equals(stage)) {
					warning(message);
					return;
				}
				show("Overlap Lens [" + stage + "] " + message);
			}

			@Override
			public void step(final String stage, final int done, final int total, final String message) {
				final String line = "Overlap Lens [" + stage + " " + Progress.count(done, total, start) + "] " + message;
				status.showStatus(done, total, line);
				log.info(line);
				if (task != null) {
					task.setProgressMaximum(total);
					task.setProgressValue(done);
					task.setStatusMessage(line);
				}
			}

			@Override
			public void warning(final String message) {
				final String m = OptionNames.asParameters(message, parameterNames());
				status.showStatus("Overlap Lens: " + m);
				log.warn("Overlap Lens: " + m);
			}

			@Override
			public boolean cancelled() {
				return stopRequested || !headless() && ij.IJ.escapePressed();
			}

			private void show(final String line) {
				final String m = OptionNames.asParameters(line, parameterNames());
				status.showStatus(m);
				log.info(m);
				if (task != null) task.setStatusMessage(m);
			}
		};
	}

	/** The names of this command's parameters (its @Parameter fields other than services and the context). */
	Set<String> parameterNames() {
		final Set<String> names = new LinkedHashSet<>();
		for (final Field f : ModelParameters.fields(getClass(), true)) names.add(f.getName());
		return names;
	}

	/**
	 * SciJava remembers a macro's values before the command runs (measured: after {@code model=bogus} every later
	 * macro call without {@code model} failed the same way); a refused value must not outlive its run, so the
	 * parameter the message starts with (as every option error does) goes back to its default.
	 */
	private void forgetRefusedValue(final String message) {
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("^([A-Za-z][A-Za-z0-9]*)").matcher(message);
		if (!m.find() || !parameterNames().contains(m.group(1)) || getContext() == null) return;
		final org.scijava.prefs.PrefService prefs = getContext().getService(org.scijava.prefs.PrefService.class);
		if (prefs != null) prefs.remove(getClass(), m.group(1));
	}

	/** The parameters a macro may set: {@link #parameterNames()} less the headings (message items). */
	Set<String> macroKeys() {
		final Set<String> names = new LinkedHashSet<>();
		for (final Field f : ModelParameters.fields(getClass(), false)) names.add(f.getName());
		return names;
	}

	protected boolean headless() {
		return GraphicsEnvironment.isHeadless() || ui != null && ui.isHeadless();
	}

	/** Shows figures as ImageJ windows and tables (first row = header) as results tables, unless headless. */
	protected void show(final Map<String, BufferedImage> figures, final Map<String, List<List<String>>> tables) {
		if (headless()) return;
		for (final Map.Entry<String, BufferedImage> f : figures.entrySet())
			new ij.ImagePlus(f.getKey(), f.getValue()).show();
		for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
			final List<List<String>> rows = t.getValue();
			if (rows.isEmpty()) continue;
			final ij.measure.ResultsTable rt = new ij.measure.ResultsTable();
			final List<String> header = rows.get(0);
			for (final List<String> row : rows.subList(1, rows.size())) {
				rt.incrementCounter();
				for (int c = 0; c < header.size() && c < row.size(); c++) {
					final String v = row.get(c);
					try {
						rt.addValue(header.get(c), Double.parseDouble(v));
					}
					catch (final NumberFormatException e) {
						rt.addValue(header.get(c), v);
					}
				}
			}
			rt.show(t.getKey());
		}
	}
}
