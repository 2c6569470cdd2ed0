package org.overlaplens.trakem2;

import java.nio.charset.StandardCharsets;
import java.util.List;

import org.overlaplens.util.Encoder;

/**
 * A new TrakEM2 project (its content, for the caller to write): one layer holding one patch per tile, each placed by a pure
 * translation, with the header, DOCTYPE and elements TrakEM2's loader needs (see
 * docs/trakem2.md). Used by the synthetic montage generator and by tests.
 */
public final class TrakEM2ProjectCreator {

	private TrakEM2ProjectCreator() {}

	/** One tile of the new project. */
	public static final class NewPatch {
		public final String title, relativeFilePath;
		public final int width, height, type;
		public final double min, max, tx, ty;

		/**
		 * @param type 0 GRAY8, 1 GRAY16 (TrakEM2's ImagePlus types)
		 * @param tx, ty world position of the tile's top-left pixel
		 */
		public NewPatch(final String title, final String relativeFilePath, final int width, final int height,
			final int type, final double min, final double max, final double tx, final double ty)
		{
			if (width < 1 || height < 1) throw new IllegalArgumentException("tile size must be positive");
			this.title = title;
			this.relativeFilePath = relativeFilePath;
			this.width = width;
			this.height = height;
			this.type = type;
			this.min = min;
			this.max = max;
			this.tx = tx;
			this.ty = ty;
		}
	}

	/** Project-wide oids: the layer set, the layer, then one per patch, then the display. */
	private static final int LAYER_SET_OID = 3, LAYER_OID = 4, FIRST_PATCH_OID = 5;

	/** The project file (ISO-8859-1, as its XML declaration says), for the caller to write. */
	public static Encoder encode(final String projectTitle, final List<NewPatch> patches) {
		if (patches.isEmpty()) throw new IllegalArgumentException("a project needs at least one tile");
		return Encoder.of(text(projectTitle, patches, unuidFor(projectTitle, patches)), StandardCharsets.ISO_8859_1);
	}

	static String text(final String projectTitle, final List<NewPatch> patches, final String unuid) {
		final StringBuilder b = new StringBuilder(4096 + 600 * patches.size());
		b.append("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n");
		b.append(TrakEM2Doctype.newProjectDoctype()).append('\n');
		b.append("<trakem2>\n");
		b.append("\t<project \n");
		line(b, 2, "id", "0");
		b.append("\t\t").append("title=\"").append(XmlText.encodeTitle(projectTitle)).append("\"\n");
		line(b, 2, "unuid", unuid);
		line(b, 2, "mipmaps_folder", Unuid.mipmapsFolder(unuid));
		line(b, 2, "storage_folder", "");
		line(b, 2, "mipmaps_format", "4");
		line(b, 2, "image_resizing_mode", "Area downsampling");
		line(b, 2, "mesh_resolution", "32");
		b.append("\t>\n\t</project>\n");

		double layerW = 0, layerH = 0;
		for (final NewPatch p : patches) {
			layerW = Math.max(layerW, p.tx + p.width);
			layerH = Math.max(layerH, p.ty + p.height);
		}
		b.append("\t<t2_layer_set\n");
		line(b, 2, "oid", Integer.toString(LAYER_SET_OID));
		line(b, 2, "width", "20.0");
		line(b, 2, "height", "20.0");
		line(b, 2, "transform", "matrix(1.0,0.0,0.0,1.0,0.0,0.0)");
		line(b, 2, "title", "Top Level");
		line(b, 2, "links", "");
		line(b, 2, "layer_width", XmlText.number(Math.ceil(layerW)));
		line(b, 2, "layer_height", XmlText.number(Math.ceil(layerH)));
		line(b, 2, "rot_x", "0.0");
		line(b, 2, "rot_y", "0.0");
		line(b, 2, "rot_z", "0.0");
		line(b, 2, "snapshots_quality", "true");
		line(b, 2, "snapshots_mode", "Full");
		line(b, 2, "color_cues", "true");
		line(b, 2, "area_color_cues", "true");
		line(b, 2, "avoid_color_cue_colors", "false");
		line(b, 2, "n_layers_color_cue", "0");
		line(b, 2, "paint_arrows", "true");
		line(b, 2, "paint_tags", "true");
		line(b, 2, "paint_edge_confidence_boxes", "true");
		line(b, 2, "prepaint", "false");
		line(b, 2, "preload_ahead", "0");
		b.append("\t>\n");
		b.append("\t\t<t2_calibration\n");
		line(b, 3, "pixelWidth", "1.0");
		line(b, 3, "pixelHeight", "1.0");
		line(b, 3, "pixelDepth", "1.0");
		line(b, 3, "xOrigin", "0.0");
		line(b, 3, "yOrigin", "0.0");
		line(b, 3, "zOrigin", "0.0");
		line(b, 3, "info", "null");
		line(b, 3, "valueUnit", "Gray Value");
		line(b, 3, "timeUnit", "sec");
		line(b, 3, "unit", "pixel");
		b.append("\t\t/>\n");
		b.append("\t\t<t2_layer oid=\"").append(LAYER_OID).append("\"\n");
		b.append("\t\t\t thickness=\"1.0\"\n\t\t\t z=\"0.0\"\n\t\t\t title=\"\"\n\t\t>\n");
		int oid = FIRST_PATCH_OID;
		for (final NewPatch p : patches) {
			b.append("\t\t\t<t2_patch\n");
			line(b, 4, "oid", Integer.toString(oid++));
			line(b, 4, "width", XmlText.number(p.width));
			line(b, 4, "height", XmlText.number(p.height));
			line(b, 4, "transform", XmlText.matrix(new double[] { 1, 0, 0, 1, p.tx, p.ty }));
			b.append("\t\t\t\ttitle=\"").append(XmlText.encodeTitle(p.title)).append("\"\n");
			line(b, 4, "links", "");
			line(b, 4, "type", Integer.toString(p.type));
			line(b, 4, "file_path", p.relativeFilePath.replace('\\', '/'));
			line(b, 4, "style", "fill-opacity:1.0;stroke:#ffff00;");
			line(b, 4, "o_width", Integer.toString(p.width));
			line(b, 4, "o_height", Integer.toString(p.height));
			line(b, 4, "min", XmlText.number(p.min));
			line(b, 4, "max", XmlText.number(p.max));
			line(b, 4, "mres", "32");
			b.append("\t\t\t>\n\t\t\t</t2_patch>\n");
		}
		b.append("\t\t</t2_layer>\n");
		b.append("\t</t2_layer_set>\n");
		b.append("\t<t2_display id=\"").append(oid).append("\"\n");
		line(b, 2, "layer_id", Integer.toString(LAYER_OID));
		line(b, 2, "c_alphas", "-1");
		line(b, 2, "c_alphas_state", "-1");
		line(b, 2, "x", "0");
		line(b, 2, "y", "0");
		line(b, 2, "magnification", "0.25");
		line(b, 2, "srcrect_x", "0");
		line(b, 2, "srcrect_y", "0");
		line(b, 2, "srcrect_width", Long.toString((long) Math.ceil(layerW)));
		line(b, 2, "srcrect_height", Long.toString((long) Math.ceil(layerH)));
		line(b, 2, "scroll_step", "1");
		b.append("\t/>\n");
		b.append("</trakem2>\n");
		return b.toString();
	}

	private static void line(final StringBuilder b, final int tabs, final String name, final String value) {
		for (int i = 0; i < tabs; i++) b.append('\t');
		b.append(XmlText.attribute(name, value)).append('\n');
	}

	/** A TrakEM2-style unuid ("millis.n.n"), derived from the content so the same input gives the same file. */
	static String unuidFor(final String title, final List<NewPatch> patches) {
		final StringBuilder key = new StringBuilder(title);
		for (final NewPatch p : patches)
			key.append('|').append(p.relativeFilePath).append(',').append(p.width).append(',').append(p.height)
				.append(',').append(p.tx).append(',').append(p.ty).append(',').append(p.type);
		return Unuid.fromKey(key.toString());
	}
}
