package org.overlaplens.testmontage;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * A minimal TrakEM2 project, written here from docs/trakem2.md and not by the project's own
 * TrakEM2ProjectCreator, so the reader is tested on a file it did not write: ISO-8859-1, a DOCTYPE whose
 * internal subset declares {@code project} once, one layer set with one layer of patches placed by pure
 * translations. Attributes are in another order and with other number formatting than the project's
 * writer uses (both are legal: TrakEM2 ignores attribute order).
 */
final class ProjectXml {

	/** One patch: its oid, image (relative to the XML's folder), source size, grey type and display range. */
	static final class Patch {
		final String oid, title, file;
		final int width, height, type;
		final double min, max, tx, ty;

		Patch(final String oid, final String title, final String file, final int width, final int height, final int type,
			final double min, final double max, final double tx, final double ty)
		{
			this.oid = oid;
			this.title = title;
			this.file = file;
			this.width = width;
			this.height = height;
			this.type = type;
			this.min = min;
			this.max = max;
			this.tx = tx;
			this.ty = ty;
		}
	}

	private ProjectXml() {}

	static String text(final String title, final List<Patch> patches) {
		final StringBuilder b = new StringBuilder(2048 + 400 * patches.size());
		b.append("<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n");
		b.append("<!DOCTYPE trakem2_anything [\n");
		b.append("\t<!ELEMENT trakem2 (project,t2_layer_set,t2_display)>\n");
		b.append("\t<!ELEMENT project (anything)>\n");
		b.append("\t<!ATTLIST project id NMTOKEN #REQUIRED>\n");
		b.append("\t<!ATTLIST project unuid NMTOKEN #REQUIRED>\n");
		b.append("\t<!ATTLIST project title CDATA #REQUIRED>\n");
		b.append("\t<!ATTLIST project mipmaps_folder CDATA #REQUIRED>\n");
		b.append("\t<!ATTLIST project storage_folder CDATA #REQUIRED>\n");
		b.append("\t<!ELEMENT t2_layer_set (t2_layer)>\n");
		b.append("\t<!ELEMENT t2_layer (t2_patch)>\n");
		b.append("\t<!ATTLIST t2_layer oid NMTOKEN #REQUIRED>\n");
		b.append("\t<!ATTLIST t2_layer z NMTOKEN #REQUIRED>\n");
		b.append("\t<!ELEMENT t2_patch (ict_transform,ict_transform_list)>\n");
		for (final String a : new String[] { "oid", "width", "height", "transform", "title", "file_path", "type", "o_width",
			"o_height", "min", "max" })
			b.append("\t<!ATTLIST t2_patch ").append(a).append(" CDATA #IMPLIED>\n");
		b.append("\t<!ELEMENT ict_transform EMPTY>\n");
		b.append("\t<!ATTLIST ict_transform class CDATA #REQUIRED>\n");
		b.append("\t<!ATTLIST ict_transform data CDATA #REQUIRED>\n");
		b.append("\t<!ELEMENT ict_transform_list (ict_transform|iict_transform)*>\n");
		b.append("\t<!ELEMENT t2_display EMPTY>\n");
		b.append("] >\n\n<trakem2>\n");
		final String unuid = Long.toString(Math.abs((long) title.hashCode() * 2654435761L + patches.size()));
		b.append("  <project id=\"0\" title=\"").append(escape(title)).append("\" unuid=\"").append(unuid)
			.append("\" mipmaps_folder=\"trakem2.").append(unuid).append("/trakem2.mipmaps/\" storage_folder=\"\"")
			.append(" mesh_resolution=\"32\">\n  </project>\n");
		double w = 0, h = 0;
		for (final Patch p : patches) {
			w = Math.max(w, p.tx + p.width);
			h = Math.max(h, p.ty + p.height);
		}
		b.append("  <t2_layer_set oid=\"2\" transform=\"matrix(1,0,0,1,0,0)\" title=\"Top Level\" layer_width=\"")
			.append(num(w)).append("\" layer_height=\"").append(num(h)).append("\">\n");
		b.append("    <t2_layer oid=\"1\" thickness=\"1\" z=\"0\" title=\"\">\n");
		for (final Patch p : patches) {
			b.append("      <t2_patch file_path=\"").append(escape(p.file)).append("\" oid=\"").append(p.oid)
				.append("\" title=\"").append(escape(p.title)).append("\" type=\"").append(p.type)
				.append("\" o_width=\"").append(p.width).append("\" o_height=\"").append(p.height)
				.append("\" width=\"").append(p.width).append("\" height=\"").append(p.height)
				.append("\" min=\"").append(num(p.min)).append("\" max=\"").append(num(p.max))
				.append("\" transform=\"matrix(1,0,0,1,").append(num(p.tx)).append(',').append(num(p.ty))
				.append(")\" links=\"\" />\n");
		}
		b.append("    </t2_layer>\n  </t2_layer_set>\n");
		b.append("  <t2_display id=\"9\" layer_id=\"1\" x=\"0\" y=\"0\" magnification=\"0.25\" />\n</trakem2>\n");
		return b.toString();
	}

	static void write(final Path file, final String title, final List<Patch> patches) throws IOException {
		final Path tmp = file.resolveSibling(file.getFileName() + ".tmp");
		Files.write(tmp, text(title, patches).getBytes(StandardCharsets.ISO_8859_1));
		Files.move(tmp, file, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
	}

	/** Shortest decimal that reads back as the same double (a plain integer where it is one). */
	static String num(final double v) {
		if (v == Math.rint(v) && Math.abs(v) < 1e15) return Long.toString((long) v);
		return java.math.BigDecimal.valueOf(v).toPlainString();
	}

	private static String escape(final String s) {
		return s.replace("&", "&amp;").replace("<", "&lt;").replace("\"", "&quot;");
	}
}
