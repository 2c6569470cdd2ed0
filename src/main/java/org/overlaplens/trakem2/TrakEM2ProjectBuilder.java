package org.overlaplens.trakem2;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A TrakEM2 project made in memory from tiles described elsewhere (render tile specs): layers by z, patches with
 * an absolute image path, an affine placement and any coordinate transforms applied before it. The text is a
 * project TrakEM2 opens (DOCTYPE, layer set, display) and is read back by {@link TrakEM2ProjectReader}, so the
 * rest of OverlapLens sees the same {@link TrakEM2Project} as for a project file. Patch oids are numbered in
 * order from 5 (after the layer set and layers' oids come the patches), as {@link TrakEM2ProjectCreator} does.
 */
public final class TrakEM2ProjectBuilder {

	/** One patch: title (e.g. render's tileId), image, source size, placement, intensity range (NaN: none). */
	public static final class Patch {
		final String title;
		final Path image;
		final int width, height;
		final double[] affine;
		final double min, max;
		final List<CoordinateTransformSpec> transforms;

		public Patch(final String title, final Path image, final int width, final int height, final double[] affine,
			final double min, final double max, final List<CoordinateTransformSpec> transforms)
		{
			this.title = title;
			this.image = image.toAbsolutePath().normalize();
			this.width = width;
			this.height = height;
			this.affine = affine.clone();
			this.min = min;
			this.max = max;
			this.transforms = new ArrayList<>(transforms);
		}
	}

	private final List<Double> zs = new ArrayList<>();
	private final List<List<Patch>> layers = new ArrayList<>();

	/** Adds a layer (call in the order the layers should have). */
	public List<Patch> layer(final double z) {
		final List<Patch> l = new ArrayList<>();
		zs.add(z);
		layers.add(l);
		return l;
	}

	/** The project, read back as if from {@code file} (which names it in messages; it is not read or written). */
	public TrakEM2Project build(final Path file, final String title) {
		return TrakEM2ProjectReader.parse(file, text(title).getBytes(StandardCharsets.UTF_8));
	}

	String text(final String title) {
		int patches = 0;
		for (final List<Patch> l : layers) patches += l.size();
		final int layerSetOid = 3, firstLayerOid = 5 + patches;
		final StringBuilder key = new StringBuilder(title);
		final StringBuilder b = new StringBuilder(4096 + 700 * patches);
		b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n").append(TrakEM2Doctype.newProjectDoctype()).append('\n');
		b.append("<trakem2>\n");
		final int at = b.length();
		b.append("\t<t2_layer_set ").append(XmlText.attribute("oid", Integer.toString(layerSetOid)))
			.append(" width=\"20.0\" height=\"20.0\" transform=\"matrix(1.0,0.0,0.0,1.0,0.0,0.0)\" title=\"Top Level\"")
			.append(" links=\"\" layer_width=\"20.0\" layer_height=\"20.0\" rot_x=\"0.0\" rot_y=\"0.0\" rot_z=\"0.0\"")
			.append(" snapshots_quality=\"true\" snapshots_mode=\"Full\" color_cues=\"true\" area_color_cues=\"true\"")
			.append(" avoid_color_cue_colors=\"false\" n_layers_color_cue=\"0\" paint_arrows=\"true\" paint_tags=\"true\"")
			.append(" paint_edge_confidence_boxes=\"true\" prepaint=\"false\" preload_ahead=\"0\">\n");
		b.append("\t\t<t2_calibration pixelWidth=\"1.0\" pixelHeight=\"1.0\" pixelDepth=\"1.0\" xOrigin=\"0.0\"")
			.append(" yOrigin=\"0.0\" zOrigin=\"0.0\" info=\"null\" valueUnit=\"Gray Value\" timeUnit=\"sec\" unit=\"pixel\" />\n");
		int oid = 5;
		for (int li = 0; li < layers.size(); li++) {
			b.append("\t\t<t2_layer ").append(XmlText.attribute("oid", Integer.toString(firstLayerOid + li)))
				.append(" thickness=\"1.0\" ").append(XmlText.attribute("z", XmlText.number(zs.get(li))))
				.append(" title=\"\">\n");
			for (final Patch p : layers.get(li)) {
				b.append("\t\t\t<t2_patch ").append(XmlText.attribute("oid", Integer.toString(oid++))).append(' ')
					.append(XmlText.attribute("width", XmlText.number(p.width))).append(' ')
					.append(XmlText.attribute("height", XmlText.number(p.height))).append(' ')
					.append(XmlText.attribute("transform", XmlText.matrix(p.affine))).append(" title=\"")
					.append(XmlText.encodeTitle(p.title)).append("\" links=\"\" ")
					.append(XmlText.attribute("file_path", p.image.toString().replace('\\', '/')))
					.append(" style=\"fill-opacity:1.0;stroke:#ffff00;\" ")
					.append(XmlText.attribute("o_width", Integer.toString(p.width))).append(' ')
					.append(XmlText.attribute("o_height", Integer.toString(p.height)));
				if (Double.isFinite(p.min) && Double.isFinite(p.max)) b.append(' ')
					.append(XmlText.attribute("min", XmlText.number(p.min))).append(' ')
					.append(XmlText.attribute("max", XmlText.number(p.max)));
				b.append(" mres=\"32\">\n");
				if (p.transforms.size() == 1) b.append("\t\t\t\t").append(p.transforms.get(0).toXml("\t\t\t\t", "\n")).append('\n');
				else if (p.transforms.size() > 1) b.append("\t\t\t\t").append(CoordinateTransformSpec.list(p.transforms)
					.toXml("\t\t\t\t", "\n")).append('\n');
				b.append("\t\t\t</t2_patch>\n");
				key.append('|').append(p.image).append(',').append(XmlText.matrix(p.affine));
			}
			b.append("\t\t</t2_layer>\n");
		}
		b.append("\t</t2_layer_set>\n");
		b.append("\t<t2_display id=\"").append(oid + layers.size() + 1).append("\" ")
			.append(XmlText.attribute("layer_id", Integer.toString(firstLayerOid)))
			.append(" c_alphas=\"-1\" c_alphas_state=\"-1\" x=\"0\" y=\"0\" magnification=\"0.25\" srcrect_x=\"0\"")
			.append(" srcrect_y=\"0\" srcrect_width=\"1024\" srcrect_height=\"1024\" scroll_step=\"1\" />\n");
		b.append("</trakem2>\n");
		final String unuid = Unuid.fromKey(key.toString());
		b.insert(at, "\t<project id=\"0\" " + XmlText.attribute("title", XmlText.encodeTitle(title)) + " " +
			XmlText.attribute("unuid", unuid) + " " + XmlText.attribute("mipmaps_folder", Unuid.mipmapsFolder(unuid)) +
			" storage_folder=\"\" mipmaps_format=\"4\" image_resizing_mode=\"Area downsampling\" mesh_resolution=\"32\">\n" +
			"\t</project>\n");
		return b.toString();
	}
}
