package org.overlaplens.sift;

import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.OverlapLensException;

/**
 * {@code --features mpicbg}: mpicbg's {@code FloatArray2DSIFT} (what TrakEM2 and Fiji's SIFT plugins run) on the
 * same region and margin as {@link Sift}, through reflection, so that the plugin builds without mpicbg (it is not
 * on Maven Central) and uses it wherever it is on the classpath (Fiji ships it). The image is prepared as
 * mpicbg's own {@code mpicbg.ij.SIFT} prepares it (intensities on [0,1], blurred to the initial sigma from an
 * assumed 0.5), at full resolution: unlike Fiji's dialog default of 1024 px, nothing is shrunk.
 * <p>
 * What is mpicbg's own: the scale space, its fixed DoG contrast and edge thresholds (our contrastThreshold and
 * edgeThreshold do not apply), orientations (always; {@code upright} does not apply), descriptors. The descriptor
 * is brought to OpenCV's units as {@link Sift}'s are (unit length, clipped at 0.2, unit length again, times 512,
 * at most 255), so that the report's t = 200 means the same for both.
 */
public final class MpicbgSift {

	static final String SIFT = "mpicbg.imagefeatures.FloatArray2DSIFT";

	/** The one-line refusal where mpicbg cannot be loaded. */
	public static final String ABSENT = "--features mpicbg: mpicbg is not on the classpath (it ships with Fiji; " +
		"outside Fiji put mpicbg.jar on the class path, or use --features overlaplens)";

	private MpicbgSift() {}

	/** The class loader that sees mpicbg: ours (Fiji's plugin loader), else the thread's context loader; null if none. */
	static ClassLoader loader() {
		for (final ClassLoader l : new ClassLoader[] { MpicbgSift.class.getClassLoader(), Thread.currentThread()
			.getContextClassLoader() })
		{
			if (l == null) continue;
			try {
				Class.forName(SIFT, false, l);
				return l;
			}
			catch (final ClassNotFoundException | LinkageError e) {
				// not here; try the next
			}
		}
		return null;
	}

	public static boolean available() {
		return loader() != null;
	}

	/** Throws the one-line refusal ({@link #ABSENT}) unless mpicbg can be loaded. */
	public static void require() {
		if (!available()) throw OverlapLensException.badOption(ABSENT);
	}

	/** Features inside roi (null: the whole image), as {@link Sift#extract} returns them: source pixels, sorted. */
	public static List<Feature> extract(final PixelSource source, Region roi, final SiftParameters params) {
		params.validate();
		final ClassLoader loader = loader();
		if (loader == null) throw OverlapLensException.badOption(ABSENT);
		if (roi == null) roi = Region.whole(source);
		final int iw = source.width(), ih = source.height();
		if (!roi.insideImage(iw, ih))
			throw new IllegalArgumentException("region " + roi + " is not inside the " + iw + " x " + ih + " image");
		final int m = params.roiMargin;
		final int ex0 = Math.max(0, Math.floorDiv(roi.x - m, Sift.ALIGN) * Sift.ALIGN);
		final int ey0 = Math.max(0, Math.floorDiv(roi.y - m, Sift.ALIGN) * Sift.ALIGN);
		final int w = (int) Math.min(iw, (long) roi.x + roi.width + m) - ex0;
		final int h = (int) Math.min(ih, (long) roi.y + roi.height + m) - ey0;
		final float[] pixels = Sift.read(source, ex0, ey0, w, h);
		final List<Feature> out = new ArrayList<>();
		try {
			for (final Object f : run(loader, pixels, w, h, params)) {
				final double[] loc = (double[]) f.getClass().getField("location").get(f);
				final double x = ex0 + loc[0], y = ey0 + loc[1];
				if (!roi.containsPoint(x, y)) continue;
				final Class<?> fc = f.getClass();
				out.add(new Feature(x, y, fc.getField("scale").getDouble(f), fc.getField("orientation").getDouble(f),
					openCvUnits((float[]) fc.getField("descriptor").get(f))));
			}
		}
		catch (final ReflectiveOperationException | ClassCastException e) {
			throw unexpected(e);
		}
		out.sort(FeatureOrder.INSTANCE);
		return out;
	}

	/** mpicbg's FloatArray2DSIFT on a [0,1] image, prepared as mpicbg.ij.SIFT does; its Feature objects. */
	private static List<?> run(final ClassLoader loader, final float[] pixels, final int w, final int h,
		final SiftParameters p) throws ReflectiveOperationException
	{
		final Class<?> siftClass = Class.forName(SIFT, true, loader);
		final Class<?> paramClass = Class.forName(SIFT + "$Param", true, loader);
		final Class<?> array = Class.forName("mpicbg.imagefeatures.FloatArray2D", true, loader);
		final Class<?> filter = Class.forName("mpicbg.imagefeatures.Filter", true, loader);
		final Object param = paramClass.getConstructor().newInstance();
		paramClass.getField("fdSize").setInt(param, p.fdSize);
		paramClass.getField("fdBins").setInt(param, p.fdBins);
		paramClass.getField("steps").setInt(param, p.steps);
		paramClass.getField("minOctaveSize").setInt(param, p.minOctaveSize);
		paramClass.getField("maxOctaveSize").setInt(param, p.maxOctaveSize);
		paramClass.getField("initialSigma").setFloat(param, (float) p.initialSigma);
		final Constructor<?> newArray = array.getConstructor(float[].class, int.class, int.class);
		Object image = newArray.newInstance(pixels, w, h);
		// from the assumed blur to the initial sigma (mpicbg.ij.SIFT assumes 0.5; so do our defaults)
		final double blur = Math.sqrt(Math.max(p.initialSigma * p.initialSigma - p.inputSigma * p.inputSigma, 0.01));
		final float[] kernel = (float[]) filter.getMethod("createGaussianKernel", float.class, boolean.class).invoke(null,
			(float) blur, true);
		image = invoke(filter.getMethod("convolveSeparable", array, float[].class, float[].class), null, image, kernel,
			kernel);
		final Object sift = siftClass.getConstructor(paramClass).newInstance(param);
		invoke(siftClass.getMethod("init", array), sift, image);
		return (List<?>) invoke(siftClass.getMethod("run", int.class), sift, p.maxOctaveSize);
	}

	private static Object invoke(final Method method, final Object target, final Object... args)
		throws IllegalAccessException
	{
		try {
			return method.invoke(target, args);
		}
		catch (final InvocationTargetException e) {
			final Throwable cause = e.getCause();
			if (cause instanceof RuntimeException) throw (RuntimeException) cause;
			if (cause instanceof Error) throw (Error) cause;
			throw new IllegalStateException(cause);
		}
	}

	private static OverlapLensException unexpected(final Exception e) {
		return new OverlapLensException("--features mpicbg: this mpicbg is not the one expected (" + e + ")", e);
	}

	/**
	 * mpicbg's descriptor (histogram bins scaled so the largest is 0.2, no unit length) in OpenCV's units: unit
	 * length, each bin clipped at 0.2, unit length again, times 512, rounded, at most 255 (as {@link Sift}'s).
	 */
	static byte[] openCvUnits(final float[] d) {
		double n = 0;
		for (final float v : d) n += (double) v * v;
		final double[] u = new double[d.length];
		double n2 = 0;
		for (int i = 0; i < d.length; i++) {
			u[i] = n > 0 ? Math.min(0.2, d[i] / Math.sqrt(n)) : 0;
			n2 += u[i] * u[i];
		}
		final byte[] out = new byte[d.length];
		final double s = n2 > 0 ? 512 / Math.sqrt(n2) : 0;
		for (int i = 0; i < d.length; i++) out[i] = (byte) Math.min(255, (int) Math.round(u[i] * s));
		return out;
	}
}
