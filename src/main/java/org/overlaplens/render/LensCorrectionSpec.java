package org.overlaplens.render;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Collections;

/**
 * The lens correction as render keeps it: a leaf of {@code mpicbg.trakem2.transform.NonLinearCoordinateTransform}
 * (the same maths and data string as TrakEM2's {@code lenscorrection.NonLinearTransform}) with an id, by which
 * tile specs reference it ({@code {"type": "ref", "refId": ...}} from transformIdToSpecMap), and the label "lens",
 * which render's clients use to find the lens correction among a tile's transforms. It maps raw tile pixels to
 * corrected ones and goes first in a tile's transform list.
 */
public final class LensCorrectionSpec {

	private LensCorrectionSpec() {}

	/** The spec for a data string; its id is derived from the data string, so the same model gives the same id. */
	public static TransformSpec of(final String dataString) {
		return TransformSpec.leaf(idFor(dataString), Collections.singletonList(TransformSpec.LENS_LABEL),
			TilePlacementSpec.MPICBG_LENS, dataString);
	}

	/** "overlap-lens_" and the first 12 hex digits of the data string's SHA-256. */
	static String idFor(final String dataString) {
		try {
			final byte[] h = MessageDigest.getInstance("SHA-256").digest(dataString.getBytes(StandardCharsets.UTF_8));
			final StringBuilder b = new StringBuilder("overlap-lens_");
			for (int i = 0; i < 6; i++) b.append(String.format("%02x", h[i] & 0xff));
			return b.toString();
		}
		catch (final NoSuchAlgorithmException e) {
			throw new IllegalStateException("SHA-256 is part of every Java runtime", e);
		}
	}
}
