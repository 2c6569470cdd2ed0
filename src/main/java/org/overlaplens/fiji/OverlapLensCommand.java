package org.overlaplens.fiji;

import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.pipeline.Progress;
import org.scijava.app.StatusService;
import org.scijava.command.ContextCommand;
import org.scijava.log.LogService;
import org.scijava.plugin.Parameter;
import org.scijava.ui.UIService;

/**
 * What the Overlap Lens Fiji commands share: progress to Fiji's status bar and log, user errors as a
 * cancel reason (one line, as on the command line) instead of an exception dialog, and - when not
 * headless - figures as image windows and tables as results tables.
 */
public abstract class OverlapLensCommand extends ContextCommand {

	@Parameter
	private StatusService status;

	@Parameter
	private LogService log;

	@Parameter(required = false)
	private UIService ui;

	protected abstract void execute();

	@Override
	public final void run() {
		try {
			execute();
		}
		catch (final OverlapLensException e) {
			log.error("Overlap Lens: " + e.getMessage());
			status.showStatus("Overlap Lens: " + e.getMessage());
			cancel(e.getMessage());
		}
	}

	protected LogService log() {
		return log;
	}

	protected Progress progress() {
		return (stage, message) -> {
			status.showStatus("Overlap Lens [" + stage + "] " + message);
			if ("warning".equals(stage)) log.warn("Overlap Lens: " + message);
			else log.info("Overlap Lens [" + stage + "] " + message);
		};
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
