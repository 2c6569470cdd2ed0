package org.overlaplens.trakem2;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.zip.GZIPOutputStream;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.model.PointMap;

/**
 * A corrected copy of a TrakEM2 project, made by editing its original text: for each corrected patch
 * only width, height, transform (the bounding-box rule of docs/trakem2.md), the dropped
 * ct_id and the new coordinate-transform child change; the DOCTYPE gains missing ict_* declarations and
 * the project a new unuid and mipmaps folder (so TrakEM2 regenerates its previews). Every other byte -
 * comments, attribute order and layout, unknown elements - stays as it was. Returns the file's bytes for the
 * caller to write (apply and undistort through util.AtomicFiles, estimate through its output folder), and
 * refuses an output path that is the input.
 */
public final class TrakEM2ProjectWriter {

	private TrakEM2ProjectWriter() {}

	/** A replacement of text[start, end) by text (an insertion when start == end). */
	private static final class Edit {
		final int start, end, order;
		final String text;

		Edit(final int start, final int end, final String text, final int order) {
			this.start = start;
			this.end = end;
			this.text = text;
			this.order = order;
		}
	}

	/**
	 * A corrected project ready to write (by the caller: this class writes no file): the file's bytes (gzipped
	 * for .gz) and its new mipmaps_folder.
	 */
	public static final class Corrected {
		public final byte[] bytes;
		/** Relative to the folder of the output file; null when no patch was corrected. */
		public final String mipmapsFolder;

		Corrected(final byte[] bytes, final String mipmapsFolder) {
			this.bytes = bytes;
			this.mipmapsFolder = mipmapsFolder;
		}
	}

	/**
	 * The corrected project for the file {@code out}, without writing it.
	 *
	 * @param newTransforms patch oid -> the coordinate transform to add (distorted raw source pixels ->
	 *          corrected pixels); applied after any CT the patch already has
	 * @param out where the corrected project will be (.xml, or gzipped when it ends in .gz): its folder is what
	 *          relative image paths are written against; must not be the input
	 * @param replaceLens swap a lens correction the patch already has for the new transform (keeping its
	 *          other transforms, in their order) instead of appending to it
	 */
	public static Corrected prepare(final TrakEM2Project project,
		final Map<String, CoordinateTransformSpec> newTransforms, final Path out, final boolean replaceLens)
	{
		return prepare(project, newTransforms, out, replaceLens, java.util.Collections.<String, double[]> emptyMap());
	}

	/**
	 * @param placements patch oid -> the patch affine after its coordinate transforms (world = placement o CT;
	 *          {a, b, c, d, e, f}, without the bounding-box origin, which is added): the patch moves there. A patch
	 *          not named keeps its place (its affine, less the old transform's box origin).
	 */
	public static Corrected prepare(final TrakEM2Project project,
		final Map<String, CoordinateTransformSpec> newTransforms, final Path out, final boolean replaceLens,
		final Map<String, double[]> placements)
	{
		refuseInput(project.file, out);
		final String[] mipmaps = new String[1];
		final String text = correctedText(project, newTransforms, out.toAbsolutePath().normalize().getParent(),
			replaceLens, mipmaps, placements);
		return new Corrected(projectBytes(out, text, project), mipmaps[0]);
	}

	/** The project text as the file out holds it: in the project's encoding, gzipped when out ends in .gz. */
	private static byte[] projectBytes(final Path out, final String text, final TrakEM2Project project) {
		final byte[] bytes = XmlText.encode(text, project.charset);
		if (!out.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gz")) return bytes;
		final java.io.ByteArrayOutputStream b = new java.io.ByteArrayOutputStream(bytes.length / 4 + 64);
		try (GZIPOutputStream z = new GZIPOutputStream(b, 1 << 16)) {
			z.write(bytes);
		}
		catch (final IOException e) {
			throw new IllegalStateException("in-memory gzip cannot fail", e);
		}
		return b.toByteArray();
	}

	/**
	 * Where the (empty) mipmaps folder a corrected project names belongs, for the caller to create
	 * ({@link #MIPMAPS_FOLDER}): TrakEM2 resolves a relative {@code mipmaps_folder} against the folder holding
	 * the XML file (FSLoader.parseXMLOptions; not the storage folder). Without it TrakEM2 makes one itself and
	 * warns that the mipmaps may be "out of synch". Null when {@code mipmapsFolder} is.
	 */
	public static Path mipmapsDir(final Path xml, final String mipmapsFolder) {
		if (mipmapsFolder == null) return null;
		return xml.toAbsolutePath().normalize().getParent().resolve(mipmapsFolder).normalize();
	}

	/** What the mipmaps folder is called in a message ("cannot create ...: permission denied"). */
	public static final String MIPMAPS_FOLDER = "the corrected project's mipmaps folder";

	/**
	 * A copy of the project whose patches {@code newImages} names show other image files (undistort's corrected
	 * tiles): only their file_path changes, written relative to {@code out}'s folder when the image lies below it,
	 * else absolute; the project gets a new unuid and mipmaps folder, as the old previews show the old pixels.
	 *
	 * @param out where the new project will be (its folder for the relative paths); not written here
	 * @return the project's bytes and its new {@code mipmaps_folder}, relative to out's folder (for
	 *         {@link #mipmapsDir})
	 */
	public static Corrected relinked(final TrakEM2Project project, final Map<String, java.nio.file.Path> newImages,
		final Path out)
	{
		return relinked(project, newImages, out, java.util.Collections.<String, int[]> emptyMap());
	}

	/**
	 * As {@link #relinked(TrakEM2Project, Map, Path)}, where the new image of a patch named in {@code frames}
	 * is a larger canvas {x, y, width, height}: its pixel (0, 0) is the old image's coordinate (x, y). The patch's
	 * o_width, o_height, width and height become the canvas size and its transform starts at the canvas origin
	 * (AT * T(x, y)), so the image content stays where it was.
	 */
	public static Corrected relinked(final TrakEM2Project project, final Map<String, java.nio.file.Path> newImages,
		final Path out, final Map<String, int[]> frames)
	{
		refuseInput(project.file, out);
		final Path outDir = out.toAbsolutePath().normalize().getParent();
		final List<Edit> edits = new ArrayList<>();
		final java.util.Set<Integer> relinked = new java.util.HashSet<>();
		final StringBuilder key = new StringBuilder(String.valueOf(project.unuid)).append("|relinked");
		for (final Map.Entry<String, Path> e : new TreeMap<>(newImages).entrySet()) {
			final TrakEM2Patch p = project.patch(e.getKey());
			if (p == null) throw OverlapLensException.inFile(project.file, "has no patch with oid " + e.getKey());
			final XmlTextScanner.Attr a = project.scan.elements.get(p.elementIndex).attr("file_path");
			relinked.add(a.valueStart);
			final Path img = e.getValue().toAbsolutePath().normalize();
			final String path = img.startsWith(outDir) ? outDir.relativize(img).toString() : img.toString();
			edits.add(new Edit(a.valueStart, a.valueEnd, XmlText.escapeAttribute(path.replace('\\', '/')), edits.size()));
			key.append('|').append(e.getKey()).append(':').append(path);
			final int[] f = frames.get(e.getKey());
			if (f != null) {
				final XmlTextScanner.Element pe = project.scan.elements.get(p.elementIndex);
				final double[] at = p.affine();
				translate(at, f[0], f[1]);
				setAttribute(project.text, pe, "transform", XmlText.matrix(at), edits);
				for (final String n : new String[] { "o_width", "width" })
					setAttribute(project.text, pe, n, n.startsWith("o_") ? String.valueOf(f[2]) : XmlText.number(f[2]), edits);
				for (final String n : new String[] { "o_height", "height" })
					setAttribute(project.text, pe, n, n.startsWith("o_") ? String.valueOf(f[3]) : XmlText.number(f[3]), edits);
				key.append('@').append(java.util.Arrays.toString(f));
			}
		}
		// the other patches keep their images, relative paths rewritten for the new folder
		final List<Edit> relocated = new ArrayList<>();
		relocateImages(project, outDir, relocated);
		for (final Edit r : relocated)
			if (!relinked.contains(r.start)) edits.add(new Edit(r.start, r.end, r.text, edits.size()));
		final String unuid = Unuid.fromKey(key.toString());
		final XmlTextScanner.Element pe = project.scan.elements.get(project.projectElementIndex);
		setAttribute(project.text, pe, "unuid", unuid, edits);
		final String mipmaps = Unuid.mipmapsFolder(unuid);
		setAttribute(project.text, pe, "mipmaps_folder", mipmaps, edits);
		return new Corrected(projectBytes(out, apply(project.text, edits), project), mipmaps);
	}

	/** Refuses an output path that is the input (also through a link), before any work is done. */
	public static void refuseInput(final Path input, final Path out) {
		if (AtomicFiles.sameFile(input, out))
			throw OverlapLensException.inFile(out, "is the input project; write the corrected project to a new file");
	}

	/**
	 * The corrected text for a file in {@code outDir} (the input text itself when newTransforms is empty and
	 * the folder is the input's).
	 */
	static String correctedText(final TrakEM2Project project, final Map<String, CoordinateTransformSpec> newTransforms,
		final Path outDir)
	{
		return correctedText(project, newTransforms, outDir, false, new String[1], java.util.Collections
			.<String, double[]> emptyMap());
	}

	private static String correctedText(final TrakEM2Project project,
		final Map<String, CoordinateTransformSpec> newTransforms, final Path outDir, final boolean replaceLens,
		final String[] mipmaps, final Map<String, double[]> placements)
	{
		final String t = project.text;
		final List<Edit> edits = new ArrayList<>();
		relocateImages(project, outDir, edits);
		if (newTransforms.isEmpty()) return apply(t, edits);
		final String nl = t.contains("\r\n") ? "\r\n" : "\n";
		// TrakEM2 finds a CT kept only in its file (ct_id, no inline child) under trakem2.<unuid>/trakem2.cts/:
		// the new unuid would lose it, and so would a correction of that patch
		for (final TrakEM2Patch p : project.patches())
			if (p.ctId != null && p.transforms.isEmpty())
				throw OverlapLensException.atLine(project.file, p.line, "patch " + p.oid + " keeps its coordinate " +
					"transform only in TrakEM2's CT folder (ct_id=" + p.ctId + "), not in the XML; re-save the project " +
					"in TrakEM2 (File > Save) so the XML includes it, then apply again");
		final TreeMap<String, CoordinateTransformSpec> sorted = new TreeMap<>(newTransforms);
		final StringBuilder key = new StringBuilder(String.valueOf(project.unuid));
		for (final Map.Entry<String, CoordinateTransformSpec> e : sorted.entrySet()) {
			final TrakEM2Patch p = project.patch(e.getKey());
			if (p == null) throw OverlapLensException.inFile(project.file, "has no patch with oid " + e.getKey());
			final double[] placement = placements.get(e.getKey());
			editPatch(project, p, e.getValue(), replaceLens, placement, nl, edits);
			key.append('|').append(e.getKey()).append(':').append(e.getValue().toXml("", "\n"));
			if (placement != null) key.append('@').append(XmlText.matrix(placement));
		}
		// DOCTYPE: the CT declarations TrakEM2 needs for the new children
		final List<String> missing = TrakEM2Doctype.missingCtDeclarations(t.substring(project.scan.subsetStart,
			project.scan.subsetEnd));
		if (!missing.isEmpty()) {
			final int at = project.scan.subsetEnd;
			final StringBuilder b = new StringBuilder();
			if (at > 0 && t.charAt(at - 1) != '\n') b.append(nl);
			for (final String d : missing) b.append('\t').append(d).append(nl);
			edits.add(new Edit(at, at, b.toString(), edits.size()));
		}
		// replacing and appending write different projects even where the texts agree (no earlier lens
		// correction): from one input into one folder they must not share a mipmaps folder
		if (!replaceLens) key.append("|append");
		// project: new unuid and mipmaps folder, so no stale (uncorrected) mipmaps are shown
		final String unuid = Unuid.fromKey(key.toString());
		final XmlTextScanner.Element pe = project.scan.elements.get(project.projectElementIndex);
		setAttribute(t, pe, "unuid", unuid, edits);
		mipmaps[0] = Unuid.mipmapsFolder(unuid);
		setAttribute(t, pe, "mipmaps_folder", mipmaps[0], edits);
		return apply(t, edits);
	}

	/**
	 * Relative file_path values resolve against the folder holding the XML: a project written to another
	 * folder gets them relative to that folder, or it would open with every image missing.
	 */
	private static void relocateImages(final TrakEM2Project project, final Path outDir, final List<Edit> edits) {
		final Path inDir = project.file.toAbsolutePath().normalize().getParent();
		if (outDir == null || inDir == null || outDir.equals(inDir)) return;
		for (final TrakEM2Patch p : project.patches()) {
			final XmlTextScanner.Element e = project.scan.elements.get(p.elementIndex);
			final XmlTextScanner.Attr a = e.attr("file_path");
			if (a == null) continue;
			// escapes cannot change whether a path starts with '/' or a drive letter
			final String raw = project.text.substring(a.valueStart, a.valueEnd).replace('\\', '/');
			if (TrakEM2ProjectReader.isAbsolute(raw)) continue;
			String rel = outDir.relativize(p.imagePath.toAbsolutePath().normalize()).toString().replace('\\', '/');
			if (p.sliceIndex >= 0) rel += "-----#slice=" + p.sliceIndex;
			edits.add(new Edit(a.valueStart, a.valueEnd, XmlText.escapeAttribute(rel), edits.size()));
		}
	}

	private static void editPatch(final TrakEM2Project project, final TrakEM2Patch p, final CoordinateTransformSpec ct,
		final boolean replaceLens, final double[] placement, final String nl, final List<Edit> edits)
	{
		final String t = project.text;
		if (p.transforms.size() > 1)
			throw OverlapLensException.atLine(project.file, p.line, "patch " + p.oid +
				" has " + p.transforms.size() + " coordinate transform children; expected at most one");
		final CoordinateTransformSpec old = p.transforms.isEmpty() ? null : p.transforms.get(0);
		final double[] at = p.affine();
		final boolean replace = replaceLens && old != null && old.containsLensCorrection();
		final CoordinateTransformSpec swapped = replace ? old.withLensCorrection(ct) : null;
		final PointMap newMap = evaluate(project, p, replace ? swapped : ct, "the new");
		final PointMap combined;
		if (replace) {
			// AT0 = AT_xml * T(-box(C0)); the patch's transform becomes C0 with its lens correction swapped
			final TransformBoundingBox box0 = box(project, p, evaluate(project, p, old, "the existing"));
			translate(at, -box0.x, -box0.y);
			combined = newMap;
		}
		else if (old != null) {
			// AT_xml already holds the old CT's box: AT0 = AT_xml * T(-box(C0))
			final PointMap oldMap = evaluate(project, p, old, "the existing");
			final TransformBoundingBox box0 = box(project, p, oldMap);
			translate(at, -box0.x, -box0.y);
			combined = (x, y, o) -> {
				oldMap.apply(x, y, o);
				newMap.apply(o[0], o[1], o);
			};
		}
		else combined = newMap;
		// the patch moves to the given placement (after its transforms), else it keeps its own
		if (placement != null) System.arraycopy(placement, 0, at, 0, 6);
		final TransformBoundingBox box = box(project, p, combined);
		translate(at, box.x, box.y);

		final XmlTextScanner.Element e = project.scan.elements.get(p.elementIndex);
		setAttribute(t, e, "width", XmlText.number(box.width), edits);
		setAttribute(t, e, "height", XmlText.number(box.height), edits);
		setAttribute(t, e, "transform", XmlText.matrix(at), edits);
		final XmlTextScanner.Attr ctId = e.attr("ct_id");
		if (ctId != null) edits.add(new Edit(ctId.spaceStart, ctId.valueEnd + 1, "", edits.size()));

		final String tagIndent = indentOf(t, e.start);
		final String childIndent = tagIndent + (tagIndent.contains(" ") && !tagIndent.contains("\t") ? "  " : "\t");
		if (old == null) {
			if (e.selfClosing) {
				final String name = t.substring(e.start + 1, e.start + 1 + e.name.length());
				edits.add(new Edit(e.close, e.end, ">" + nl + childIndent + ct.toXml(childIndent, nl) + nl + tagIndent +
					"</" + name + ">", edits.size()));
			}
			else edits.add(new Edit(e.end, e.end, nl + childIndent + ct.toXml(childIndent, nl), edits.size()));
			return;
		}
		final XmlTextScanner.Element oe = project.scan.elements.get(old.elementIndex);
		final String oldIndent = indentOf(t, oe.start);
		if (replace) edits.add(new Edit(oe.start, oe.endTagEnd, swapped.toXml(oldIndent, nl), edits.size()));
		else if (old.element.equals("ict_transform_list") && !oe.selfClosing) {
			// append to the existing list: [C0..., C]
			final String endIndent = indentOf(t, oe.endTagStart);
			final boolean ownLine = endIndent.length() > 0 || (oe.endTagStart > 0 && t.charAt(oe.endTagStart - 1) == '\n');
			final String inner = endIndent + "\t";
			edits.add(new Edit(oe.endTagStart, oe.endTagStart, ownLine ? "\t" + ct.toXml(inner, nl) + nl + endIndent :
				ct.toXml("", ""), edits.size()));
		}
		else {
			// wrap: <ict_transform_list> old new </ict_transform_list>
			final String inner = oldIndent + "\t";
			edits.add(new Edit(oe.start, oe.endTagEnd, "<ict_transform_list>" + nl + inner + t.substring(oe.start,
				oe.endTagEnd) + nl + inner + ct.toXml(inner, nl) + nl + oldIndent + "</ict_transform_list>", edits.size()));
		}
	}

	private static PointMap evaluate(final TrakEM2Project project, final TrakEM2Patch p,
		final CoordinateTransformSpec ct, final String which)
	{
		try {
			return CoordinateTransforms.toPointMap(ct);
		}
		catch (final IllegalArgumentException x) {
			throw OverlapLensException.atLine(project.file, p.line, "patch " + p.oid + ": " + which +
				" coordinate transform cannot be evaluated: " + x.getMessage());
		}
	}

	private static TransformBoundingBox box(final TrakEM2Project project, final TrakEM2Patch p, final PointMap m) {
		try {
			return TransformBoundingBox.of(m, p.oWidth, p.oHeight, p.mres);
		}
		catch (final IllegalArgumentException x) {
			throw OverlapLensException.atLine(project.file, p.line, "patch " + p.oid + ": " + x.getMessage());
		}
	}

	/** at = at * T(tx, ty): e' = e + a tx + c ty, f' = f + b tx + d ty. */
	static void translate(final double[] at, final double tx, final double ty) {
		at[4] += at[0] * tx + at[2] * ty;
		at[5] += at[1] * tx + at[3] * ty;
	}

	private static void setAttribute(final String t, final XmlTextScanner.Element e, final String name,
		final String value, final List<Edit> edits)
	{
		final XmlTextScanner.Attr a = e.attr(name);
		if (a != null) {
			edits.add(new Edit(a.valueStart, a.valueEnd, XmlText.escapeAttribute(value), edits.size()));
			return;
		}
		// a missing attribute goes after the last one, separated the same way
		final XmlTextScanner.Attr last = e.attrs.isEmpty() ? null : e.attrs.get(e.attrs.size() - 1);
		final int at = last == null ? e.start + 1 + e.name.length() : last.valueEnd + 1;
		final String sep = last == null ? " " : t.substring(last.spaceStart, last.nameStart);
		edits.add(new Edit(at, at, sep + XmlText.attribute(name, value), edits.size()));
	}

	/** The whitespace between the start of the line and offset (empty when other text precedes it). */
	private static String indentOf(final String t, final int offset) {
		int i = offset;
		while (i > 0 && (t.charAt(i - 1) == ' ' || t.charAt(i - 1) == '\t')) i--;
		if (i > 0 && t.charAt(i - 1) != '\n' && t.charAt(i - 1) != '\r') return "";
		return t.substring(i, offset);
	}

	private static String apply(final String t, final List<Edit> edits) {
		// at one offset, insertions come before a replacement starting there
		edits.sort(Comparator.comparingInt((Edit x) -> x.start).thenComparingInt(x -> x.end > x.start ? 1 : 0)
			.thenComparingInt(x -> x.order));
		final StringBuilder b = new StringBuilder(t.length() + 256 * edits.size());
		int pos = 0;
		for (final Edit e : edits) {
			if (e.start < pos) throw new IllegalStateException("overlapping edits at " + e.start);
			b.append(t, pos, e.start).append(e.text);
			pos = e.end;
		}
		return b.append(t, pos, t.length()).toString();
	}
}
