package org.overlaplens.pipeline;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.overlaplens.fit.LensFit;

/** What an estimate run leaves behind, for callers that show it (Fiji) rather than read the files. */
public final class EstimateResult {

	private final Path outDir;
	private final Map<String, BufferedImage> figures;
	private final Map<String, List<List<String>>> tables;
	private final Map<String, Object> resultJson;
	private final LensFit fit;

	public EstimateResult(final Path outDir, final LensFit fit, final Map<String, Object> resultJson,
		final Map<String, BufferedImage> figures, final Map<String, List<List<String>>> tables)
	{
		this.outDir = outDir;
		this.fit = fit;
		this.resultJson = resultJson;
		this.figures = figures;
		this.tables = tables;
	}

	public Path report() {
		return outDir.resolve("report.html");
	}

	public Path resultFile() {
		return outDir.resolve("result.json");
	}

	/** The fit itself (model, placements, residuals, uncertainty). */
	public LensFit fit() {
		return fit;
	}

	public Map<String, Object> resultJson() {
		return resultJson;
	}

	/** Figure title -> image, in report order. */
	public Map<String, BufferedImage> figures() {
		return figures;
	}

	/** Table title -> rows, the first row being the header. */
	public Map<String, List<List<String>>> tables() {
		return tables;
	}
}
