package org.overlaplens.render;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * A transform spec of Janelia's render web service as JSON holds it: a leaf ({@code "type": "leaf"}, or no
 * type in older files: {@code className} + {@code dataString}), a list ({@code "type": "list"},
 * {@code specList}, applied first to last) or a reference ({@code "type": "ref"}, {@code refId}), each with an
 * optional {@code id} and {@code metaData} ({@code {"labels": ["lens"]}} marks a lens correction). Every member,
 * known or not, is kept in its order, so a spec is written back exactly as it was read.
 */
public final class TransformSpec {

	public static final String LEAF = "leaf", LIST = "list", REF = "ref";
	/** render's label of a lens-correction transform (TransformSpecMetaData.LENS_CORRECTION_LABEL). */
	public static final String LENS_LABEL = "lens";

	/** The members as read (specList replaced by {@link #children} when written). */
	private final Map<String, Object> members;
	private final List<TransformSpec> children;

	private TransformSpec(final Map<String, Object> members, final List<TransformSpec> children) {
		this.members = members;
		this.children = Collections.unmodifiableList(children);
	}

	/**
	 * A spec from parsed JSON (a Map from io/Json). Types render does not know to OverlapLens (e.g.
	 * "interpolated") are kept as they are but cannot be evaluated.
	 *
	 * @param file names the file in messages; where says which spec, e.g. "tile t1 transforms"
	 */
	@SuppressWarnings("unchecked")
	public static TransformSpec parse(final Object json, final Object file, final String where) {
		if (!(json instanceof Map)) throw OverlapLensException.inFile(file, where + ": a transform spec must be a JSON object");
		final Map<String, Object> m = new LinkedHashMap<>((Map<String, Object>) json);
		final Object type = m.get("type");
		if (type != null && !(type instanceof String))
			throw OverlapLensException.inFile(file, where + ": \"type\" must be a string");
		final List<TransformSpec> children = new ArrayList<>();
		if (LIST.equals(type)) {
			final Object list = m.get("specList");
			if (!(list instanceof List)) throw OverlapLensException.inFile(file, where + ": a list spec needs a \"specList\" array");
			int i = 0;
			for (final Object c : (List<Object>) list) children.add(parse(c, file, where + "[" + i++ + "]"));
		}
		else if (REF.equals(type)) {
			if (!(m.get("refId") instanceof String)) throw OverlapLensException.inFile(file, where + ": a ref spec needs a \"refId\" string");
		}
		else if (type == null || LEAF.equals(type)) {
			if (!(m.get("className") instanceof String) || !(m.get("dataString") instanceof String))
				throw OverlapLensException.inFile(file, where + ": a leaf spec needs \"className\" and \"dataString\" strings");
		}
		if (m.containsKey("id") && m.get("id") != null && !(m.get("id") instanceof String))
			throw OverlapLensException.inFile(file, where + ": \"id\" must be a string");
		return new TransformSpec(m, children);
	}

	/** A list of the given specs (a tile's "transforms" in render's current form). */
	public static TransformSpec list(final List<TransformSpec> specs) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("type", LIST);
		m.put("specList", new ArrayList<>());
		return new TransformSpec(m, new ArrayList<>(specs));
	}

	/** A new leaf with render's members in render's order: id, type, metaData (labels), className, dataString. */
	public static TransformSpec leaf(final String id, final List<String> labels, final String className,
		final String dataString)
	{
		final Map<String, Object> m = new LinkedHashMap<>();
		if (id != null) m.put("id", id);
		m.put("type", LEAF);
		if (labels != null && !labels.isEmpty()) {
			final Map<String, Object> meta = new LinkedHashMap<>();
			meta.put("labels", new ArrayList<Object>(labels));
			m.put("metaData", meta);
		}
		m.put("className", className);
		m.put("dataString", dataString);
		return new TransformSpec(m, new ArrayList<>());
	}

	/** "leaf", "list", "ref" or what the file says; a spec without a type is a leaf. */
	public String type() {
		final Object t = members.get("type");
		return t == null ? LEAF : (String) t;
	}

	public boolean isLeaf() {
		return LEAF.equals(type());
	}

	public boolean isList() {
		return LIST.equals(type());
	}

	public boolean isRef() {
		return REF.equals(type());
	}

	public String id() {
		return (String) members.get("id");
	}

	public String className() {
		return (String) members.get("className");
	}

	public String dataString() {
		return (String) members.get("dataString");
	}

	public String refId() {
		return (String) members.get("refId");
	}

	public List<TransformSpec> children() {
		return children;
	}

	/** metaData.labels (empty when absent). */
	@SuppressWarnings("unchecked")
	public List<String> labels() {
		final Object meta = members.get("metaData");
		if (!(meta instanceof Map)) return Collections.emptyList();
		final Object labels = ((Map<String, Object>) meta).get("labels");
		if (!(labels instanceof List)) return Collections.emptyList();
		final List<String> out = new ArrayList<>();
		for (final Object o : (List<Object>) labels) if (o instanceof String) out.add((String) o);
		return out;
	}

	/** The JSON object, every member in its original order (children written the same way). */
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>(members);
		if (isList()) {
			final List<Object> list = new ArrayList<>();
			for (final TransformSpec c : children) list.add(c.toJson());
			m.put("specList", list);
		}
		return m;
	}

	/**
	 * The leaves this spec applies, in order: lists flattened, references replaced by the spec of that id in
	 * {@code shared} (render's transformIdToSpecMap), followed through references to references.
	 */
	public List<TransformSpec> leaves(final Map<String, TransformSpec> shared, final Object file, final String where) {
		final List<TransformSpec> out = new ArrayList<>();
		collect(shared, file, where, out, 0);
		return out;
	}

	private void collect(final Map<String, TransformSpec> shared, final Object file, final String where,
		final List<TransformSpec> out, final int depth)
	{
		if (depth > 64) throw OverlapLensException.inFile(file, where + ": transform references nest too deeply (a cycle?)");
		if (isList()) for (final TransformSpec c : children) c.collect(shared, file, where, out, depth + 1);
		else if (isRef()) {
			final TransformSpec target = shared.get(refId());
			if (target == null) throw OverlapLensException.inFile(file, where + ": references transform \"" + refId() +
				"\", which the file does not define (transformIdToSpecMap)");
			target.collect(shared, file, where, out, depth + 1);
		}
		else if (isLeaf()) out.add(this);
		else throw OverlapLensException.inFile(file, where + ": transform spec type \"" + type() +
			"\" is not supported by OverlapLens (leaf, list and ref are)");
	}

	@Override
	public String toString() {
		return isLeaf() ? "leaf[" + className() + "]" : isRef() ? "ref[" + refId() + "]" : type() + children;
	}
}
