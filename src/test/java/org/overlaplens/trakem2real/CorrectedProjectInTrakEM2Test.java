package org.overlaplens.trakem2real;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.PointMap;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.trakem2.TransformBoundingBox;
import org.overlaplens.util.Json;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NamedNodeMap;
import org.w3c.dom.NodeList;

/**
 * The corrected project of {@code estimate} in real TrakEM2 (a child JVM, driver open_projects.groovy): it opens,
 * TrakEM2 maps every patch as corrected.xml and result.json say, mipmaps and transformed images work, a save and
 * reopen keeps the transform; and {@code apply} onto a project TrakEM2 saved itself keeps all TrakEM2 wrote.
 */
class CorrectedProjectInTrakEM2Test {

	@TempDir
	static Path dir;

	static Map<String, Object> answer, result;
	static Path montage, lens;

	/** The shared montage, its estimate, and the driver's look at both projects. */
	@BeforeAll
	@SuppressWarnings("unchecked")
	static void estimateAndOpenInTrakEM2() throws Exception {
		RealTrakEM2.assumeAvailable();
		// TrakEM2 saves the raw project: a copy of the shared montage
		montage = Files.createDirectories(dir.resolve("montage"));
		try (java.util.stream.Stream<Path> files = Files.list(SharedMontage.project().getParent())) {
			for (final Path f : (Iterable<Path>) files::iterator) Files.copy(f, montage.resolve(f.getFileName()));
		}
		lens = SharedMontage.lens();
		result = (Map<String, Object>) Json.read(lens.resolve("result.json"));
		final Path work = Files.createDirectories(dir.resolve("work"));
		answer = RealTrakEM2.run("open_projects.groovy", dir, false, montage.resolve("project.xml").toString(), lens
			.resolve("corrected.xml").toString(), work.toString()).answer;
	}

	@SuppressWarnings("unchecked")
	static List<Map<String, Object>> patches(final String key) {
		return (List<Map<String, Object>>) answer.get(key);
	}

	@SuppressWarnings("unchecked")
	static NonLinearTransform resultTransform() {
		return NonLinearTransform.parse((String) ((Map<String, Object>) result.get("nonlinear_transform")).get("data"));
	}

	/** corrected.xml's own statement of where patch p's pixel (x, y) lands: AT_xml T(-box) NLT(x, y). */
	static double[] stated(final TrakEM2Patch p, final NonLinearTransform nlt, final double x, final double y) {
		final TransformBoundingBox box = TransformBoundingBox.of(nlt, p.oWidth, p.oHeight, p.mres);
		final double[] a = p.affine(), u = new double[2];
		nlt.apply(x, y, u);
		final double bx = u[0] - box.x, by = u[1] - box.y;
		return new double[] { a[0] * bx + a[2] * by + a[4], a[1] * bx + a[3] * by + a[5] };
	}

	@Test
	@SuppressWarnings("unchecked")
	void everyPatchCarriesTheNonLinearTransformOfResultJson() {
		final NonLinearTransform nlt = resultTransform();
		assertEquals(4, patches("corrected").size());
		for (final Map<String, Object> p : patches("corrected")) {
			final List<Map<String, Object>> cts = (List<Map<String, Object>>) p.get("cts");
			assertEquals(1, cts.size(), p.get("oid") + ": " + cts);
			assertEquals("lenscorrection.NonLinearTransform", cts.get(0).get("class"));
			// TrakEM2 writes the data back in its own number format: the same transform, number for number
			assertEquals(nlt, NonLinearTransform.parse((String) cts.get(0).get("data")), "patch " + p.get("oid"));
		}
		for (final Map<String, Object> p : patches("raw"))
			assertTrue(((List<?>) p.get("cts")).isEmpty(), "the raw project has no transform");
	}

	/**
	 * TrakEM2's mapping (its full coordinate transform, image pixel to world) of a 5 x 5 grid of each patch equals
	 * corrected.xml's transform and affine within 1e-3 px; and, less the placement, result.json's model up to an
	 * affine (the NonLinearTransform approximates the model within its stated max_fit_error_px).
	 */
	@Test
	@SuppressWarnings("unchecked")
	void trakem2MapsEachPatchAsCorrectedXmlAndResultJsonSay() {
		final TrakEM2Project corrected = TrakEM2ProjectReader.read(lens.resolve("corrected.xml"));
		final NonLinearTransform nlt = resultTransform();
		final PointMap model = ModelJson.fromJson((Map<String, Object>) result.get("model"), "result.json");
		final double fitError = ((Number) ((Map<String, Object>) result.get("nonlinear_transform")).get(
			"max_fit_error_px")).doubleValue();
		double worst = 0, worstModel = 0;
		for (final Map<String, Object> p : patches("corrected")) {
			final TrakEM2Patch ours = corrected.patch((String) p.get("oid"));
			final List<double[]> trakem2 = new ArrayList<>(), raw = new ArrayList<>(), lensOnly = new ArrayList<>();
			for (final List<Number> s : (List<List<Number>>) p.get("samples")) {
				final double x = s.get(0).doubleValue(), y = s.get(1).doubleValue();
				final double[] w = { s.get(2).doubleValue(), s.get(3).doubleValue() }, e = stated(ours, nlt, x, y);
				worst = Math.max(worst, Math.hypot(w[0] - e[0], w[1] - e[1]));
				trakem2.add(w);
				raw.add(new double[] { x, y });
				final double[] m = new double[2];
				model.apply(x, y, m);
				lensOnly.add(m);
			}
			worstModel = Math.max(worstModel, AffineFit.residual(lensOnly, trakem2));
		}
		assertTrue(worst < 1e-3, "TrakEM2 maps the patches " + worst + " px away from what corrected.xml states");
		assertTrue(worstModel < fitError + 1e-3, "TrakEM2's mapping is " + worstModel +
			" px from result.json's model (modulo an affine per patch; the fit error is " + fitError + ")");
	}

	@Test
	@SuppressWarnings("unchecked")
	void mipmapsAndTransformedImagesAreBuilt() {
		final List<Map<String, Object>> mipmaps = (List<Map<String, Object>>) answer.get("mipmaps");
		assertEquals(4, mipmaps.size());
		for (final Map<String, Object> m : mipmaps) {
			assertEquals(Boolean.TRUE, m.get("updated"), "mipmaps of " + m);
			assertEquals(Boolean.TRUE, m.get("transformed"), "createTransformedImage went through the transform: " + m);
			final List<Number> box = (List<Number>) m.get("box");
			assertEquals(box.get(2).intValue(), ((Number) m.get("width")).intValue(), m.toString());
			// the corrected tile fills most of its bounding box and shows the specimen, not a blank
			assertTrue(((Number) m.get("covered")).doubleValue() > 0.9, m.toString());
			assertTrue(((Number) m.get("mean_inside")).doubleValue() > 20, m.toString());
			assertNotNull(m.get("mipmap_quarter"), "TrakEM2 serves a mipmap at 25%: " + m);
		}
		assertTrue(((Number) answer.get("mipmap_files")).intValue() >= 4, "mipmap files: " + answer.get("mipmap_files"));
		// the corrected project's own (new) mipmaps folder, so nobody sees the raw project's previews
		final String folder = (String) answer.get("mipmaps_folder");
		assertTrue(folder.startsWith(lens.toAbsolutePath().toString()), folder);
	}

	@Test
	void saveAndReopenKeepsTheTransform() {
		assertEquals(dir.resolve("work").resolve("corrected-resaved.xml").toAbsolutePath().toString(), answer.get(
			"resaved_to"));
		final List<Map<String, Object>> before = patches("corrected"), after = patches("reopened");
		assertEquals(before.size(), after.size());
		for (int i = 0; i < before.size(); i++) {
			assertEquals(before.get(i).get("cts"), after.get(i).get("cts"));
			assertEquals(before.get(i).get("affine"), after.get(i).get("affine"));
			assertEquals(before.get(i).get("samples"), after.get(i).get("samples"));
			assertEquals(Boolean.TRUE, after.get(i).get("image_exists"), after.get(i).toString());
		}
	}

	/**
	 * {@code apply} onto the project as TrakEM2 itself saved it: every element and attribute TrakEM2 wrote is still
	 * there, unchanged, but the patch geometry the correction must change (transform, width, height, the stale
	 * ct_id) and the project's unuid and mipmaps folder; the DOCTYPE is TrakEM2's, plus what a transform needs.
	 */
	@Test
	void applyOntoATrakEM2SavedProjectKeepsAllTrakEM2Wrote() throws Exception {
		final Path saved = dir.resolve("work").resolve("trakem2-saved.xml");
		assertEquals(saved.toAbsolutePath().toString(), answer.get("raw_saved_to"));
		final Path applied = dir.resolve("work").resolve("applied.xml");
		SharedMontage.cli("apply", "--model=" + lens.resolve("result.json"), "--out=" + applied, saved.toString());
		final Document before = xml(saved), after = xml(applied);
		final List<Element> a = elements(before), b = new ArrayList<>();
		for (final Element e : elements(after)) if (!e.getTagName().startsWith("ict_transform") && !e.getTagName()
			.startsWith("iict_transform")) b.add(e);
		assertEquals(a.size(), b.size(), "the same elements besides the new transforms");
		int changedPatches = 0;
		for (int i = 0; i < a.size(); i++) {
			final Element x = a.get(i), y = b.get(i);
			assertEquals(x.getTagName(), y.getTagName(), "element " + i);
			final Map<String, String> ax = attributes(x), ay = attributes(y);
			final List<String> mayChange = new ArrayList<>();
			if (x.getTagName().equals("t2_patch")) {
				mayChange.addAll(List.of("transform", "width", "height", "ct_id"));
				changedPatches++;
				assertTrue(y.getElementsByTagName("ict_transform").getLength() == 1, "a lens correction in " + ax);
			}
			if (x.getTagName().equals("project")) mayChange.addAll(List.of("unuid", "mipmaps_folder"));
			for (final Map.Entry<String, String> e : ax.entrySet())
				if (!mayChange.contains(e.getKey())) assertEquals(e.getValue(), ay.get(e.getKey()), x.getTagName() + " " +
					e.getKey());
			for (final String k : ay.keySet())
				assertTrue(ax.containsKey(k), "apply added " + k + " to " + x.getTagName());
			if (x.getTagName().equals("project")) assertNotEquals(ax.get("unuid"), ay.get("unuid"), "a new unuid");
		}
		assertEquals(4, changedPatches);
		// TrakEM2's DOCTYPE kept word for word
		final String t0 = Files.readString(saved, java.nio.charset.StandardCharsets.ISO_8859_1), t1 = Files.readString(
			applied, java.nio.charset.StandardCharsets.ISO_8859_1);
		final int start = t0.indexOf("<!DOCTYPE");
		assertTrue(start >= 0, "TrakEM2 wrote a DOCTYPE");
		for (final String line : t0.substring(start, t0.indexOf(']', start)).split("\n"))
			assertTrue(t1.contains(line.trim()), "the DOCTYPE line " + line);
		// TrakEM2's additions to a saved file survive (first_mipmap_level_saved, ct_id where unchanged)
		assertTrue(t0.contains("first_mipmap_level_saved") && t1.contains("first_mipmap_level_saved"));
	}

	static Document xml(final Path file) throws Exception {
		final DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
		f.setValidating(false);
		f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
		return f.newDocumentBuilder().parse(file.toFile());
	}

	static List<Element> elements(final Document d) {
		final List<Element> all = new ArrayList<>();
		final NodeList n = d.getElementsByTagName("*");
		for (int i = 0; i < n.getLength(); i++) all.add((Element) n.item(i));
		return all;
	}

	static Map<String, String> attributes(final Element e) {
		final Map<String, String> m = new LinkedHashMap<>();
		final NamedNodeMap a = e.getAttributes();
		for (int i = 0; i < a.getLength(); i++) m.put(a.item(i).getNodeName(), a.item(i).getNodeValue());
		return m;
	}
}
