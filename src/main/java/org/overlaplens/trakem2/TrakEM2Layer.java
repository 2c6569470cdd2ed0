package org.overlaplens.trakem2;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/** A {@code <t2_layer>}: one section, with its patches in document order. */
public final class TrakEM2Layer {

	public final String oid;
	public final double z, thickness;
	final List<TrakEM2Patch> patchList = new ArrayList<>();

	TrakEM2Layer(final String oid, final double z, final double thickness) {
		this.oid = oid;
		this.z = z;
		this.thickness = thickness;
	}

	/** The layer's own patches (not those of nested layer sets), in document order. */
	public List<TrakEM2Patch> patches() {
		return Collections.unmodifiableList(patchList);
	}
}
