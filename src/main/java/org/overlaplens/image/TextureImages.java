package org.overlaplens.image;

import org.overlaplens.util.AtomicFiles;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.synth.TextureLayer;

import ij.IJ;
import ij.ImagePlus;
import ij.process.ImageProcessor;

/**
 * Loads real EM images (e.g. the ISBI 2012 ssTEM training images) as the specimen's detail layer:
 * every PNG/TIFF in a folder, in name order, of the same height as the first, joined side by side.
 */
public final class TextureImages {

	private TextureImages() {}

	public static TextureLayer load(final Path dir, final double scale) {
		if (!Files.isDirectory(dir)) throw OverlapLensException.inFile(dir, "texture folder not found");
		final List<Path> files = new ArrayList<>();
		try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, "*.{png,PNG,tif,TIF,tiff,TIFF}")) {
			for (final Path p : ds) files.add(p);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(dir, "cannot list: " + AtomicFiles.describe(e));
		}
		Collections.sort(files);
		if (files.isEmpty()) throw OverlapLensException.inFile(dir, "no PNG or TIFF images in the texture folder");
		final List<float[]> images = new ArrayList<>();
		final List<Integer> widths = new ArrayList<>();
		int height = -1;
		for (final Path p : files) {
			final ImagePlus imp = IJ.openImage(p.toString());
			if (imp == null) throw OverlapLensException.inFile(p, "cannot read this image");
			final ImageProcessor ip = imp.getProcessor().convertToFloatProcessor();
			if (height < 0) height = ip.getHeight();
			if (ip.getHeight() != height) continue; // only same-height images can be joined
			images.add((float[]) ip.getPixels());
			widths.add(ip.getWidth());
		}
		final int[] w = new int[widths.size()];
		int total = 0;
		for (int i = 0; i < w.length; i++) total += w[i] = widths.get(i);
		final float[] joined = TextureLayer.joinSideBySide(images.toArray(new float[0][]), w, height);
		return new TextureLayer(joined, total, height, scale);
	}
}
