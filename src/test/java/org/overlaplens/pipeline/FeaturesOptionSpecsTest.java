package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.FeatureSource;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.util.OptionSpec;

class FeaturesOptionSpecsTest {

	private static FeaturesPipeline.Options given() {
		final FeaturesPipeline.Options o = FeaturesOptionSpecs.SET.defaults();
		o.image = Paths.get("a.tif");
		o.out = Paths.get("f.csv");
		return o;
	}

	@Test
	void optionsAndDefaultsAreTheCommandLines() {
		final List<String> names = new ArrayList<>();
		for (final OptionSpec<FeaturesPipeline.Options> s : FeaturesOptionSpecs.SET.specs()) names.add(s.name());
		assertEquals(Arrays.asList("image", "--out", "--force", "--roi", "--slice", "--threads", "--upright",
			"--upsample", "--contrast-threshold", "--features"), names);
		final FeaturesPipeline.Options d = FeaturesOptionSpecs.SET.defaults();
		assertEquals(1, d.slice);
		assertNull(d.roi);
		assertFalse(d.force);
		final SiftParameters sift = new SiftParameters();
		assertEquals(SiftParameters.UPRIGHT, d.sift.upright);
		assertEquals(sift.upsample, d.sift.upsample);
		assertEquals(sift.contrastThreshold, d.sift.contrastThreshold);
		assertEquals(FeatureSource.OVERLAPLENS, d.sift.features);
		assertEquals("0.04", FeaturesOptionSpecs.SET.defaultText(FeaturesOptionSpecs.SET.find("--contrast-threshold")));
		// estimate's keys come along with estimate's SIFT specs; features writes no result.json
		assertEquals(Arrays.asList("upsample", "contrast_threshold"), new ArrayList<>(FeaturesOptionSpecs.SET.toMap(d)
			.keySet()));
		given().validate();
	}

	/** SIFT's options are estimate's: set on the options' SiftParameters, bounds refused naming the option. */
	@Test
	void siftOptionsAreEstimatesAndTheirBoundsNameTheOption() {
		final FeaturesPipeline.Options o = given();
		FeaturesOptionSpecs.SET.find("--upright").set(o, false);
		FeaturesOptionSpecs.SET.find("--features").set(o, "MPICBG");
		assertFalse(o.sift.upright);
		assertEquals(FeatureSource.MPICBG, o.sift.features);
		o.sift.contrastThreshold = 1.5;
		final OverlapLensException e = assertThrows(OverlapLensException.class, o::validate);
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("--contrast-threshold "), e.getMessage());
	}

	@Test
	void roiIsFourIntegers() {
		final FeaturesPipeline.Options o = given();
		FeaturesOptionSpecs.ROI.set(o, "1, 2,30,40");
		assertEquals(30, o.roi.width);
		for (final String bad : new String[] { "1,2,3", "a,b,c,d", "0,0,0,5" })
			assertTrue(assertThrows(OverlapLensException.class, () -> FeaturesOptionSpecs.ROI.set(o, bad)).getMessage()
				.startsWith("--roi "), bad);
	}
}
