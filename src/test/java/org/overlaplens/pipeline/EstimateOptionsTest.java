package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.nio.file.Paths;
import java.util.Arrays;
import java.util.Objects;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.ModelChoice;
import org.overlaplens.sift.SiftParameters;

class EstimateOptionsTest {

	/** Gives every public field of o (and of its FitOptions and SiftParameters) a value other than its default. */
	static void setEveryField(final Object o) throws Exception {
		for (final Field f : o.getClass().getFields()) {
			if (Modifier.isStatic(f.getModifiers())) continue;
			final Class<?> t = f.getType();
			final Object old = f.get(o);
			final Object v;
			if (t == double.class) v = 12.5;
			else if (t == int.class) v = 7;
			else if (t == long.class) v = 9L;
			else if (t == boolean.class) v = !(Boolean) old;
			else if (t == Double.class) v = 3.0;
			else if (t.isEnum()) {
				final Object[] c = t.getEnumConstants();
				v = c[(Arrays.asList(c).indexOf(old) + 1) % c.length];
			}
			else if (t == int[].class) v = new int[] { 2, 1 };
			else if (t == java.nio.file.Path.class) v = Paths.get("p-" + f.getName());
			else if (t == SweepRange.class) v = new SweepRange(-1, 1, 0.5);
			else if (t == java.util.List.class) v = Arrays.asList("a", "b");
			// immutable (final fields only): copies may share it
			else if (t == org.overlaplens.model.LensPrior.class) v = new org.overlaplens.model.LensPrior("prior.json",
				"render", (x, y, out) -> {
					out[0] = x;
					out[1] = y;
				}, 2560, 2160, 5);
			else if (t == FitOptions.class || t == SiftParameters.class) {
				setEveryField(old);
				continue;
			}
			else throw new AssertionError("the test does not know how to set " + f);
			assertNotEquals(old, v, f.getName());
			f.set(o, v);
		}
	}

	/** Every public field, also of the members, equal. */
	static void assertSameFields(final Object a, final Object b) throws Exception {
		assertEquals(a.getClass(), b.getClass());
		for (final Field f : a.getClass().getFields()) {
			if (Modifier.isStatic(f.getModifiers())) continue;
			if (f.getType() == FitOptions.class || f.getType() == SiftParameters.class) {
				assertNotSame(f.get(a), f.get(b), f.getName() + " is not shared");
				assertSameFields(f.get(a), f.get(b));
			}
			else assertTrue(Objects.deepEquals(f.get(a), f.get(b)), f.getName() + " copied");
		}
	}

	@Test
	void copyCarriesEveryOptionAndSharesNothingMutable() throws Exception {
		final EstimateOptions o = new EstimateOptions();
		setEveryField(o);
		final EstimateOptions c = o.copy();
		assertSameFields(o, c);
		assertNotSame(o.tiles, c.tiles, "arrays are not shared");
		assertNotSame(o.commandLine, c.commandLine, "lists are not shared");
		assertEquals(o.toMap(), c.toMap());
		c.fit.folds = 3;
		c.sift.contrastThreshold = 0.5;
		assertEquals(7, o.fit.folds);
		assertEquals(12.5, o.sift.contrastThreshold);
	}

	@Test
	void fitOptionsAreTheFitsMemberWithEstimatesThreads() throws Exception {
		final EstimateOptions o = new EstimateOptions();
		setEveryField(o);
		final FitOptions f = o.fitOptions();
		assertEquals(o.threads, f.threads);
		f.threads = o.fit.threads;
		assertSameFields(o.fit, f);
	}

	/** The map in result.json: the keys and words of before the options model, plus the SIFT options of issue 15 (the golden test checks the bytes). */
	@Test
	void defaultMapSpellsTheOptionsAsTheCommandLine() {
		assertEquals("{tiles=all, layer=first with two or more patches, norm=200.0, window=10.0, analysis_window=59.0, " +
			"offset_tolerance=50.0, model=auto, objective=reprojection, regularizer=none, lambda=1.0, " +
			"tile_model=auto, degree=5, folds=5, seed=1, sweep_dx=null, sweep_dy=null, upsample=false, " +
			"contrast_threshold=0.04}", new EstimateOptions()
				.toMap().toString());
		final EstimateOptions o = new EstimateOptions();
		o.fit = org.overlaplens.fit.FitOptions.reportMethod();
		assertEquals("division", o.toMap().get("model"));
		assertEquals("translation", o.toMap().get("tile_model"));
	}

	@Test
	void validateBoundsEveryOptionNamingIt() {
		new EstimateOptions().validate();
		final String[][] cases = { { "offsetTolerance", "30000", "--offset-tolerance" }, { "fit.folds", "1000000",
			"--folds" }, { "fit.folds", "1", "--folds" }, { "fit.lambda", "NaN", "--lambda" }, { "norm", "-1", "--norm" },
			{ "threads", "0", "--threads" }, { "threads", "1025", "--threads" }, { "window", "Infinity", "--window" },
			{ "analysisWindow", "0", "--analysis-window" }, { "fit.degree", "0", "--degree" }, { "fit.degree", "13",
				"--degree" }, { "layer", "NaN", "--layer" } };
		for (final String[] c : cases) {
			final EstimateOptions o = new EstimateOptions();
			try {
				final Object target = c[0].startsWith("fit.") ? o.fit : o;
				final Field f = target.getClass().getField(c[0].replace("fit.", ""));
				if (f.getType() == int.class) f.setInt(target, Integer.parseInt(c[1]));
				else if (f.getType() == Double.class) f.set(target, Double.valueOf(c[1]));
				else f.setDouble(target, Double.parseDouble(c[1]));
			}
			catch (final ReflectiveOperationException e) {
				throw new AssertionError(e);
			}
			final OverlapLensException e = assertThrows(OverlapLensException.class, o::validate, c[0]);
			assertTrue(e.getMessage().startsWith(c[2]), e.getMessage());
		}
		final EstimateOptions n = new EstimateOptions();
		n.fit.model = null;
		assertTrue(assertThrows(OverlapLensException.class, n::validate).getMessage().startsWith("--model"));
		final EstimateOptions d = new EstimateOptions();
		d.tiles = new int[] { 0, 1, 0 };
		assertTrue(assertThrows(OverlapLensException.class, d::validate).getMessage().contains("twice"));
		final EstimateOptions one = new EstimateOptions();
		one.sweepDx = SweepRange.parse("--sweep-dx", "0:1:1");
		assertTrue(assertThrows(OverlapLensException.class, one::validate).getMessage().contains("go together"));
		final EstimateOptions s = new EstimateOptions();
		s.sweepDx = SweepRange.parse("--sweep-dx", "0:1:1e-300");
		s.sweepDy = SweepRange.parse("--sweep-dy", "0:0:1");
		assertTrue(assertThrows(OverlapLensException.class, s::validate).getMessage().contains("at most 10000"));
		final EstimateOptions t = new EstimateOptions();
		t.offsetTolerance = 300;
		t.validate();
		assertTrue(assertThrows(OverlapLensException.class, () -> t.validateAgainst(512, 512)).getMessage().contains(
			"half the 512 x 512 px tile"));
		t.validateAgainst(2048, 2048);
		final EstimateOptions sift = new EstimateOptions();
		sift.sift.steps = 0;
		assertThrows(IllegalArgumentException.class, sift::validate, "SIFT's own bounds are checked too");
	}
}
