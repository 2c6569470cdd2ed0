package org.overlaplens.trakem2;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * A coordinate transform as TrakEM2 stores it on a patch: a leaf ({@code <ict_transform>} or
 * {@code <iict_transform>}, a class name and its data string) or a list ({@code <ict_transform_list>},
 * {@code <iict_transform_list>}) of such, applied first to last. Kept as text; see
 * {@link CoordinateTransforms} to evaluate the known classes.
 */
public final class CoordinateTransformSpec {

	/** Lower-case element name: ict_transform, iict_transform, ict_transform_list or iict_transform_list. */
	public final String element;
	/** Class name and data string of a leaf; null for a list. */
	public final String className, data;
	/** Children of a list (empty for a leaf). */
	public final List<CoordinateTransformSpec> children;
	/** Index of the element among all start tags of the document (-1 for one not read from a file). */
	final int elementIndex;

	CoordinateTransformSpec(final String element, final String className, final String data,
		final List<CoordinateTransformSpec> children, final int elementIndex)
	{
		this.element = element;
		this.className = className;
		this.data = data;
		this.children = Collections.unmodifiableList(new ArrayList<>(children));
		this.elementIndex = elementIndex;
	}

	/** A new {@code <ict_transform class=".." data=".."/>}. */
	public static CoordinateTransformSpec ict(final String className, final String data) {
		return new CoordinateTransformSpec("ict_transform", className, data, Collections.emptyList(), -1);
	}

	/** A new {@code <ict_transform_list>} of the given transforms. */
	public static CoordinateTransformSpec list(final List<CoordinateTransformSpec> children) {
		return new CoordinateTransformSpec("ict_transform_list", null, null, children, -1);
	}

	/** Whether this is, or a list holding, a lens correction (TrakEM2's NonLinearTransform, either class name). */
	public boolean containsLensCorrection() {
		if (!isList()) return isLensCorrection(className);
		for (final CoordinateTransformSpec c : children) if (c.containsLensCorrection()) return true;
		return false;
	}

	/** Whether this is a lens correction, or a list of nothing else (a patch whose place is the lens's alone). */
	public boolean isLensCorrectionOnly() {
		if (!isList()) return isLensCorrection(className);
		for (final CoordinateTransformSpec c : children) if (!c.isLensCorrectionOnly()) return false;
		return true;
	}

	static boolean isLensCorrection(final String className) {
		return NonLinearTransform.CLASS_NAME.equals(className) || NonLinearTransform.MPICBG_CLASS_NAME.equals(className);
	}

	/**
	 * This transform with its first lens correction swapped for {@code lens} and any further one dropped, the
	 * other transforms kept in their order (null when nothing is left).
	 */
	CoordinateTransformSpec withLensCorrection(final CoordinateTransformSpec lens) {
		return replaceLens(lens, new boolean[1]);
	}

	private CoordinateTransformSpec replaceLens(final CoordinateTransformSpec lens, final boolean[] done) {
		if (!isList()) {
			if (!isLensCorrection(className)) return this;
			if (done[0]) return null;
			done[0] = true;
			return lens;
		}
		final List<CoordinateTransformSpec> kept = new ArrayList<>();
		for (final CoordinateTransformSpec c : children) {
			final CoordinateTransformSpec r = c.replaceLens(lens, done);
			if (r != null) kept.add(r);
		}
		return kept.isEmpty() ? null : new CoordinateTransformSpec(element, null, null, kept, -1);
	}

	public boolean isList() {
		return element.endsWith("_list");
	}

	/** The XML of this transform (lists one child per line, indented by one more tab). */
	public String toXml(final String indent, final String newline) {
		final StringBuilder b = new StringBuilder();
		appendXml(b, indent, newline);
		return b.toString();
	}

	private void appendXml(final StringBuilder b, final String indent, final String nl) {
		if (!isList()) {
			b.append('<').append(element).append(' ').append(XmlText.attribute("class", className)).append(' ')
				.append(XmlText.attribute("data", data)).append("/>");
			return;
		}
		b.append('<').append(element).append('>');
		for (final CoordinateTransformSpec c : children) {
			b.append(nl).append(indent).append('\t');
			c.appendXml(b, indent + "\t", nl);
		}
		b.append(nl).append(indent).append("</").append(element).append('>');
	}

	@Override
	public String toString() {
		return isList() ? element + children : element + "[" + className + "]";
	}
}
