package org.overlaplens.synth;

import org.overlaplens.model.FieldError;

import org.overlaplens.model.PointMap;

/**
 * A real lens calibration's field, made a synthetic tile's distortion (issue 15's benchmark). The
 * calibration C maps raw camera-frame pixels to corrected ones (distorted -> undistorted, like x_u of
 * eq. (1)-(2)) over a frameWidth x frameHeight frame; the tile is that frame scaled and cropped:
 * <ul>
 * <li>scale s = min(frameWidth / width, frameHeight / height), the same on both axes (so the field keeps
 * its shape; 1280 x 1080 tiles of a 2560 x 2160 frame are the frame binned 2 x 2, s = 2), and the tile
 * centred on the frame, cropping the longer side: frame = s x_d + o, o = (frame - s tile) / 2;</li>
 * <li>in tile pixels, C_t(x_d) = (C(s x_d + o) - o) / s;</li>
 * <li>the least-squares affine A of C_t on the {@link FieldError#GRID} grid is removed (a lens correction is
 * defined up to an affine), leaving x_u(x_d) = x_d + C_t(x_d) - A(x_d), whose own best affine is the
 * identity: tiles placed by pure translations.</li>
 * </ul>
 */
public final class CalibrationField implements PointMap {

	private final PointMap calibration;
	public final int frameWidth, frameHeight, width, height;
	public final double scale, offsetX, offsetY;
	/** The affine removed, {{a, b, c}, {d, e, f}} in tile pixels (C_t ~ A). */
	private final double[][] affine;

	public CalibrationField(final PointMap calibration, final int frameWidth, final int frameHeight, final int width,
		final int height)
	{
		if (frameWidth < 2 || frameHeight < 2 || width < 2 || height < 2)
			throw new IllegalArgumentException("frame and tile must be at least 2 px");
		this.calibration = calibration;
		this.frameWidth = frameWidth;
		this.frameHeight = frameHeight;
		this.width = width;
		this.height = height;
		scale = Math.min(frameWidth / (double) width, frameHeight / (double) height);
		offsetX = (frameWidth - scale * width) / 2;
		offsetY = (frameHeight - scale * height) / 2;
		final double[][] p = FieldError.grid(width, height, FieldError.GRID);
		final double[][] v = new double[p.length][2];
		for (int i = 0; i < p.length; i++) scaled(p[i][0], p[i][1], v[i]);
		affine = FieldError.affineFit(p, v);
	}

	/** C_t: the calibration in tile pixels, before its affine is removed. */
	private void scaled(final double x, final double y, final double[] out) {
		calibration.apply(scale * x + offsetX, scale * y + offsetY, out);
		out[0] = (out[0] - offsetX) / scale;
		out[1] = (out[1] - offsetY) / scale;
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		scaled(x, y, out);
		final double[] p = { x, y };
		out[0] = x + out[0] - FieldError.evaluate(affine[0], p);
		out[1] = y + out[1] - FieldError.evaluate(affine[1], p);
	}

	public double[][] removedAffine() {
		return new double[][] { affine[0].clone(), affine[1].clone() };
	}

	/** The field's own size over the tile: the error of no correction at all (identity), modulo affine. */
	public FieldError uncorrected() {
		return FieldError.of((x, y, out) -> {
			out[0] = x;
			out[1] = y;
		}, this, width, height);
	}
}
