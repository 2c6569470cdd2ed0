package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;

/** docs/macro.md quotes, word for word, the macro calls that ImageJMacroTest runs. */
class MacroDocsTest {

	private static String read(final String first, final String... more) throws Exception {
		return new String(Files.readAllBytes(Path.of(first, more)), StandardCharsets.UTF_8);
	}

	@Test
	void theDocumentedCallsAreTheTestedOnes() throws Exception {
		final String doc = read("docs", "macro.md"), shipped = read("scripts", "estimate.ijm");
		final Matcher call = Pattern.compile("```\\n(run\\(\"Estimate Lens Distortion...\", \"project=\\[\" \\+ project[^`]*?;)\\n```")
			.matcher(doc);
		assertTrue(call.find(), "docs/macro.md quotes the shipped macro's call");
		assertTrue(shipped.contains(call.group(1)), "the shipped macro's call, word for word:\n" + call.group(1));
		assertTrue(doc.contains("run(\"Estimate Lens Distortion...\", \"project=[/data/project.xml] " +
			"out=[/data/lens-options] " + ImageJMacroTest.EVERY_OPTION + "\");"), "the every-option call, word for word");
		assertTrue(doc.contains("-batch /path/to/Fiji.app/scripts/Plugins/Overlap_Lens/Estimate_Lens_Distortion_Macro.ijm") &&
			read("src", "assembly", "fiji.xml").contains("<destName>Estimate_Lens_Distortion_Macro.ijm</destName>"),
			"the shipped macro's name in Fiji");
	}
}
