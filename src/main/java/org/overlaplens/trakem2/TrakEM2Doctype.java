package org.overlaplens.trakem2;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The DOCTYPE of TrakEM2 project files. TrakEM2 re-reads the internal subset (between the first '['
 * and the next ']') to build the project template and refuses a file without it; it parses
 * non-validating, so the declarations only have to be present, not complete.
 */
public final class TrakEM2Doctype {

	private TrakEM2Doctype() {}

	/** The coordinate-transform declarations a project needs before it may hold an inline CT. */
	public static final String[] CT_DECLARATIONS = {
		"<!ELEMENT ict_transform EMPTY>",
		"<!ATTLIST ict_transform class CDATA #REQUIRED>",
		"<!ATTLIST ict_transform data CDATA #REQUIRED>",
		"<!ELEMENT iict_transform EMPTY>",
		"<!ATTLIST iict_transform class CDATA #REQUIRED>",
		"<!ATTLIST iict_transform data CDATA #REQUIRED>",
		"<!ELEMENT ict_transform_list (ict_transform|iict_transform)*>",
		"<!ELEMENT iict_transform_list (iict_transform*)>" };

	/** The declarations of a project with the generic "anything" template, as TrakEM2 writes them. */
	public static String newProjectDoctype() {
		final StringBuilder b = new StringBuilder("<!DOCTYPE trakem2_anything [\n");
		element(b, "trakem2", "(project,t2_layer_set,t2_display)");
		element(b, "project", "(anything)");
		attributes(b, "project", "id", "unuid", "title", "preprocessor", "mipmaps_folder", "storage_folder",
			"mipmaps_format", "image_resizing_mode", "mesh_resolution");
		element(b, "anything", "EMPTY");
		attributes(b, "anything", "id", "expanded");
		element(b, "t2_layer", "(t2_patch,t2_label,t2_layer_set,t2_profile)");
		attributes(b, "t2_layer", "oid", "thickness", "z", "title");
		element(b, "t2_layer_set", "(t2_prop,t2_linked_prop,t2_annot,t2_layer,t2_pipe,t2_ball,t2_area_list," +
			"t2_calibration,t2_stack,t2_treeline)");
		attributes(b, "t2_layer_set", "oid", "layer_id", "width", "height", "transform", "style", "locked", "visible", "title",
			"links", "composite", "layer_width", "layer_height", "rot_x", "rot_y", "rot_z", "snapshots_quality",
			"snapshots_mode", "color_cues", "area_color_cues", "avoid_color_cue_colors", "n_layers_color_cue",
			"paint_arrows", "paint_tags", "paint_edge_confidence_boxes", "prepaint", "preload_ahead");
		element(b, "t2_calibration", "EMPTY");
		attributes(b, "t2_calibration", "pixelWidth", "pixelHeight", "pixelDepth", "xOrigin", "yOrigin",
			"zOrigin", "info", "valueUnit", "timeUnit", "unit");
		element(b, "t2_patch", "(t2_prop,t2_linked_prop,t2_annot,ict_transform,ict_transform_list,t2_filter)");
		attributes(b, "t2_patch", "oid", "layer_id", "width", "height", "transform", "style", "locked", "visible", "title", "links",
			"composite", "file_path", "original_path", "type", "false_color", "ct", "ct_id", "o_width",
			"o_height", "pps", "min", "max", "mres", "alpha_mask_id");
		element(b, "t2_filter", "EMPTY");
		element(b, "t2_prop", "EMPTY");
		attributes(b, "t2_prop", "key", "value");
		element(b, "t2_linked_prop", "EMPTY");
		attributes(b, "t2_linked_prop", "target_id", "key", "value");
		element(b, "t2_annot", "EMPTY");
		element(b, "t2_display", "EMPTY");
		attributes(b, "t2_display", "id", "layer_id", "x", "y", "magnification", "srcrect_x", "srcrect_y",
			"srcrect_width", "srcrect_height", "scroll_step", "c_alphas", "c_alphas_state");
		for (final String d : CT_DECLARATIONS) b.append('\t').append(d).append('\n');
		return b.append("] >\n").toString();
	}

	private static void element(final StringBuilder b, final String name, final String content) {
		b.append("\t<!ELEMENT ").append(name).append(' ').append(content).append(">\n");
	}

	private static void attributes(final StringBuilder b, final String element, final String... names) {
		for (final String n : names)
			b.append("\t<!ATTLIST ").append(element).append(' ').append(n).append(" NMTOKEN #REQUIRED>\n");
	}

	/**
	 * The CT declarations missing from an internal subset (compared ignoring case and runs of
	 * whitespace), in the order of {@link #CT_DECLARATIONS}.
	 */
	public static List<String> missingCtDeclarations(final String internalSubset) {
		final String have = squeeze(internalSubset);
		final List<String> missing = new ArrayList<>();
		for (final String d : CT_DECLARATIONS)
			if (!have.contains(squeeze(d))) missing.add(d);
		return missing;
	}

	private static String squeeze(final String s) {
		return s.replaceAll("\\s+", " ").replace("( ", "(").replace(" )", ")").toLowerCase(Locale.ROOT);
	}
}
