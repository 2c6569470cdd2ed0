package org.overlaplens.trakem2;

import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import javax.xml.XMLConstants;
import javax.xml.parsers.ParserConfigurationException;
import javax.xml.parsers.SAXParser;
import javax.xml.parsers.SAXParserFactory;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.xml.sax.Attributes;
import org.xml.sax.InputSource;
import org.xml.sax.Locator;
import org.xml.sax.SAXException;
import org.xml.sax.SAXParseException;
import org.xml.sax.helpers.DefaultHandler;

/**
 * Reads a TrakEM2 project (.xml or .xml.gz) into a {@link TrakEM2Project}. Names are compared
 * ignoring case, as TrakEM2 does. The SAX parser accepts the internal DTD but loads no external
 * entity or DTD; preprocessor scripts ({@code pps}) are never run. Malformed input fails with an
 * {@link OverlapLensException} naming the file, the line and what is wrong.
 */
public final class TrakEM2ProjectReader {

	private TrakEM2ProjectReader() {}

	private static final Pattern SLICE = Pattern.compile("^(.*)-----#slice=([0-9]+)$");
	private static final Pattern ABSOLUTE = Pattern.compile("^[a-zA-Z]*:/.*$|^/.*$|[a-zA-Z]:.*$");

	/** TrakEM2's rule for an absolute file_path (after '\\' -> '/'); others are relative to the XML's folder. */
	static boolean isAbsolute(final String path) {
		return ABSOLUTE.matcher(path).matches();
	}

	/** One start tag as the SAX parser reported it. */
	private static final class Raw {
		final String name;
		final Map<String, String> attrs;
		final int parent;

		Raw(final String name, final Map<String, String> attrs, final int parent) {
			this.name = name;
			this.attrs = attrs;
			this.parent = parent;
		}
	}

	public static TrakEM2Project read(final Path file) {
		final byte[] raw;
		try {
			raw = Files.readAllBytes(file);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		return parse(file, raw);
	}

	/**
	 * The project in {@code raw}, the bytes of {@code file} (which names it in messages and anchors relative
	 * image paths; it is not read).
	 */
	public static TrakEM2Project parse(final Path file, final byte[] raw) {
		final boolean gz = raw.length >= 2 && (raw[0] & 0xff) == 0x1f && (raw[1] & 0xff) == 0x8b;
		if (!gz && file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".gz"))
			throw OverlapLensException.inFile(file, "is named .gz but is not gzip-compressed");
		final byte[] bytes = gz ? ProjectFileText.gunzip(file, raw) : raw;
		final Charset cs = ProjectFileText.charsetOf(file, bytes);
		final String text = ProjectFileText.decode(file, bytes, cs);
		XmlTextScanner.Result early = null;
		String scanError = null;
		try {
			early = XmlTextScanner.scan(text);
		}
		catch (final RuntimeException e) {
			// the SAX parser says what is wrong, with a line number; if it does not, this does
			scanError = e.getMessage();
		}
		// the JDK's parser prints a stack trace to stderr for a file that ends inside its DTD: refuse it first
		if (XmlTextScanner.UNTERMINATED_DOCTYPE.equals(scanError)) throw OverlapLensException.atLine(file,
			XmlTextScanner.lineOf(text, Math.max(0, text.indexOf("<!DOCTYPE"))), "malformed XML: " + scanError +
				" (truncated file?)");
		refuseParameterEntities(file, text, early);
		final List<Raw> elements = saxElements(file, text);
		final XmlTextScanner.Result scan;
		if (early != null) scan = early;
		else throw OverlapLensException.inFile(file, "cannot locate the XML markup in the text (" + scanError + ")");
		if (scan.elements.size() != elements.size())
			throw OverlapLensException.inFile(file, "uses entity references that expand to markup; OverlapLens cannot edit such a file");
		for (int i = 0; i < elements.size(); i++)
			if (!scan.elements.get(i).name.equals(elements.get(i).name))
				throw OverlapLensException.inFile(file, "uses entity references that expand to markup; OverlapLens cannot edit such a file");
		return build(file, text, cs, gz, elements, scan);
	}

	private static final Pattern PE_REFERENCE = Pattern.compile("%[A-Za-z_:][-A-Za-z0-9._:]*;");

	/**
	 * TrakEM2 never writes parameter entities; refusing their references keeps the DTD a plain list of
	 * declarations and avoids a JDK parser path that prints a stack trace to stderr on bad entity values.
	 */
	private static void refuseParameterEntities(final Path file, final String text, final XmlTextScanner.Result scan) {
		final String subset = scan == null ? text : scan.subsetStart < 0 ? "" : text.substring(scan.subsetStart,
			scan.subsetEnd);
		final Matcher m = PE_REFERENCE.matcher(subset);
		if (m.find()) {
			final int at = (scan == null ? 0 : scan.subsetStart) + m.start();
			throw OverlapLensException.atLine(file, XmlTextScanner.lineOf(text, at), "the DOCTYPE uses a parameter " +
				"entity (" + m.group() + "); TrakEM2 projects have none, and OverlapLens does not expand them");
		}
	}

	private static List<Raw> saxElements(final Path file, final String text) {
		final List<Raw> out = new ArrayList<>();
		final Locator[] loc = new Locator[1];
		final DefaultHandler h = new DefaultHandler() {
			final Deque<Integer> open = new ArrayDeque<>();

			@Override
			public void setDocumentLocator(final Locator l) {
				loc[0] = l;
			}

			@Override
			public void startElement(final String uri, final String local, final String qName, final Attributes a) {
				final Map<String, String> attrs = new LinkedHashMap<>();
				for (int i = 0; i < a.getLength(); i++)
					attrs.put(a.getQName(i).toLowerCase(Locale.ROOT), a.getValue(i));
				out.add(new Raw(qName.toLowerCase(Locale.ROOT), attrs, open.isEmpty() ? -1 : open.peek()));
				open.push(out.size() - 1);
			}

			@Override
			public void endElement(final String uri, final String local, final String qName) {
				open.pop();
			}

			@Override
			public InputSource resolveEntity(final String publicId, final String systemId) {
				// never fetch anything: external entities and DTDs resolve to nothing
				return new InputSource(new StringReader(""));
			}
		};
		try {
			final SAXParserFactory f = SAXParserFactory.newInstance();
			f.setNamespaceAware(false);
			f.setValidating(false);
			f.setFeature(XMLConstants.FEATURE_SECURE_PROCESSING, true);
			f.setFeature("http://xml.org/sax/features/external-general-entities", false);
			f.setFeature("http://xml.org/sax/features/external-parameter-entities", false);
			f.setFeature("http://apache.org/xml/features/nonvalidating/load-external-dtd", false);
			final SAXParser parser = f.newSAXParser();
			// a byte-order mark is part of the text (and written back) but not of the XML
			parser.parse(new InputSource(new StringReader(text.startsWith("\uFEFF") ? text.substring(1) : text)), h);
		}
		catch (final SAXParseException e) {
			final String what = e.getMessage() == null ? "malformed XML" : e.getMessage();
			throw OverlapLensException.atLine(file, Math.max(1, e.getLineNumber()),
				"malformed XML: " + what.replace('\n', ' ') + truncatedHint(what));
		}
		catch (final SAXException | ParserConfigurationException e) {
			throw OverlapLensException.inFile(file, "malformed XML: " + e.getMessage());
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		return out;
	}

	private static String truncatedHint(final String msg) {
		final String m = msg.toLowerCase(Locale.ROOT);
		return m.contains("must end") || m.contains("same entity") || m.contains("premature end") || m.contains("end of file") ? " (truncated file?)" : "";
	}

	private static TrakEM2Project build(final Path file, final String text, final Charset cs, final boolean gz,
		final List<Raw> els, final XmlTextScanner.Result scan)
	{
		if (scan.doctypeStart < 0)
			throw OverlapLensException.atLine(file, 1, "no <!DOCTYPE ...> (TrakEM2 refuses a project without one)");
		final int doctypeLine = XmlTextScanner.lineOf(text, scan.doctypeStart);
		if (scan.subsetStart < 0)
			throw OverlapLensException.atLine(file, doctypeLine, "the DOCTYPE has no internal subset [...] (TrakEM2 needs one)");
		final String subset = text.substring(scan.subsetStart, scan.subsetEnd);
		final int projectDecls = subset.toLowerCase(Locale.ROOT).split("<!element\\s+project\\s", -1).length - 1;
		if (projectDecls != 1)
			throw OverlapLensException.atLine(file, doctypeLine, "the DOCTYPE must declare <!ELEMENT project (...)> exactly once, has " + projectDecls);

		int projectIndex = -1, meshRes = -1;
		boolean layerSet = false;
		String unuid = null, mipmaps = null, storage = null;
		final List<TrakEM2Layer> layers = new ArrayList<>();
		final Map<Integer, TrakEM2Layer> layerAt = new LinkedHashMap<>();
		final Map<Integer, PatchBuilder> patchAt = new LinkedHashMap<>();
		final Map<Integer, CtNode> ctAt = new LinkedHashMap<>();
		final Path dir = file.toAbsolutePath().getParent();
		final int[] lineStarts = XmlTextScanner.lineStarts(text);
		for (int i = 0; i < els.size(); i++) {
			final Raw r = els.get(i);
			final int line = XmlTextScanner.lineOf(lineStarts, scan.elements.get(i).start);
			final XmlAttributes a = new XmlAttributes(file, line, r.name, r.attrs);
			switch (r.name) {
				case "project":
					if (projectIndex < 0) {
						projectIndex = i;
						unuid = a.get("unuid");
						mipmaps = a.get("mipmaps_folder");
						storage = a.get("storage_folder");
						if (a.get("mesh_resolution") != null) meshRes = a.positiveInt("mesh_resolution");
					}
					break;
				case "t2_layer_set":
					layerSet = true;
					break;
				case "t2_layer": {
					final TrakEM2Layer l = new TrakEM2Layer(a.required("oid"), a.real("z", 0), a.real("thickness", 1));
					layers.add(l);
					layerAt.put(i, l);
					break;
				}
				case "t2_patch": {
					int p = r.parent;
					while (p >= 0 && !els.get(p).name.equals("t2_layer")) p = els.get(p).parent;
					if (p < 0) throw OverlapLensException.atLine(file, line, "<t2_patch> outside a <t2_layer>");
					final PatchBuilder b = new PatchBuilder(a, i, line, dir, meshRes);
					patchAt.put(i, b);
					layerAt.get(p).patchList.add(null); // placeholder keeps document order
					b.layer = layerAt.get(p);
					b.slot = b.layer.patchList.size() - 1;
					break;
				}
				case "ict_transform":
				case "iict_transform":
				case "ict_transform_list":
				case "iict_transform_list": {
					final CtNode n = new CtNode(r.name, i);
					if (!n.isList()) {
						n.className = a.required("class");
						n.data = a.required("data");
					}
					if (patchAt.containsKey(r.parent)) patchAt.get(r.parent).cts.add(n);
					else if (ctAt.containsKey(r.parent)) ctAt.get(r.parent).children.add(n);
					else break; // e.g. the transform of a t2_stack: not ours
					ctAt.put(i, n);
					break;
				}
				default:
					break;
			}
		}
		if (projectIndex < 0) throw OverlapLensException.inFile(file, "no <project> element");
		if (!layerSet) throw OverlapLensException.inFile(file, "no <t2_layer_set> element (not a TrakEM2 project?)");
		for (final PatchBuilder b : patchAt.values()) b.layer.patchList.set(b.slot, b.build());
		return new TrakEM2Project(file, unuid, mipmaps, storage, meshRes, layers, text, cs, gz, scan, projectIndex);
	}

	/** A coordinate transform being read (children arrive after their list). */
	private static final class CtNode {
		final String element;
		final int index;
		String className, data;
		final List<CtNode> children = new ArrayList<>();

		CtNode(final String element, final int index) {
			this.element = element;
			this.index = index;
		}

		boolean isList() {
			return element.endsWith("_list");
		}

		CoordinateTransformSpec freeze() {
			final List<CoordinateTransformSpec> c = new ArrayList<>();
			for (final CtNode n : children) c.add(n.freeze());
			return new CoordinateTransformSpec(element, className, data, c, index);
		}
	}

	private static final class PatchBuilder {
		final XmlAttributes a;
		final int index, line, projectMres;
		final Path dir;
		final List<CtNode> cts = new ArrayList<>();
		TrakEM2Layer layer;
		int slot;

		PatchBuilder(final XmlAttributes a, final int index, final int line, final Path dir, final int projectMres) {
			this.a = a;
			this.index = index;
			this.line = line;
			this.dir = dir;
			this.projectMres = projectMres;
		}

		TrakEM2Patch build() {
			final String oid = a.required("oid");
			final int ow = a.positiveInt("o_width"), oh = a.positiveInt("o_height");
			String path = a.required("file_path").replace('\\', '/');
			int slice = -1;
			final Matcher s = SLICE.matcher(path);
			if (s.matches()) {
				path = s.group(1);
				slice = Integer.parseInt(s.group(2));
			}
			final Path image = ABSOLUTE.matcher(path).matches() ? Paths.get(path) : dir.resolve(path).normalize();
			final String title = a.get("title") == null ? "" : XmlText.decodeTitle(a.get("title"));
			final int mres = a.get("mres") != null ? a.positiveInt("mres") : projectMres > 0 ? projectMres : 32;
			final List<CoordinateTransformSpec> t = new ArrayList<>();
			for (final CtNode n : cts) t.add(n.freeze());
			return new TrakEM2Patch(oid, title, image, slice, ow, oh, a.real("width", ow), a.real("height", oh),
				a.matrix("transform"), a.get("type") == null ? -1 : a.integer("type"), a.real("min", Double.NaN),
				a.real("max", Double.NaN), mres, a.get("ct_id"), t, line, index);
		}
	}
}
