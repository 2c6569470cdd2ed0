#@ File (label = "Overlap Lens result.json", style = "open") resultFile
#@ String (label = "Patches that already have a lens correction", choices = {"refuse", "replace", "append"}, value = "refuse") existing
#@ Boolean (label = "Only patches of the model's tile size", value = true) sameSizeOnly
/*
 * Overlap Lens: apply a result.json to the TrakEM2 project in the front display, with TrakEM2's own API,
 * with the guards of the command line's apply:
 * - a patch that already has a lens correction (lenscorrection.NonLinearTransform or
 *   mpicbg.trakem2.transform.NonLinearCoordinateTransform, alone or in a transform list) makes the script
 *   refuse before anything changes, naming the patches, unless "replace" (its first lens correction is
 *   swapped for the new one, other transforms kept in order, further lens corrections dropped) or "append"
 *   (the new one after it);
 * - linked patches (an image linked to segmentations) are skipped and listed: TrakEM2 refuses to give
 *   them a coordinate transform;
 * - patches of another size than the model's tile are skipped and listed (unless the box is unticked);
 * - all changes are one undo step (Edit > Undo, or Ctrl+Z in the display).
 * Needs Fiji with TrakEM2. Open the project, bring its display to the front, open this file in Fiji's script
 * editor (language: Groovy) and run. The project file is not written: save it afterwards (File > Save as...,
 * preferably under a new name). The tests run this file unchanged in real TrakEM2 with a real display
 * (src/test/java/org/overlaplens/trakem2real/ApplyScriptInTrakEM2Test), where TrakEM2 compiled from its public
 * sources is at hand (it is not on Maven Central).
 */
import groovy.json.JsonSlurper
import ij.IJ
import ini.trakem2.display.Display
import ini.trakem2.display.Patch
import lenscorrection.NonLinearTransform

final String[] LENS_CLASSES = ["lenscorrection.NonLinearTransform", "mpicbg.trakem2.transform.NonLinearCoordinateTransform"]

def isLens = { ct -> ct != null && LENS_CLASSES.contains(ct.getClass().getName()) }
// the leaves of a (possibly nested) mpicbg CoordinateTransformList, in order
def leaves
leaves = { ct -> ct == null ? [] : ct.getClass().getName().endsWith("CoordinateTransformList") ?
	ct.getList(null).collectMany { leaves(it) } : [ct] }

def result = new JsonSlurper().parse(resultFile)
def nlt = result?.nonlinear_transform
if (nlt == null || nlt.data == null) throw new IllegalArgumentException(resultFile.toString() + ": no nonlinear_transform.data (not a result.json of Overlap Lens?)")
def tile = result?.model?.tile_size
if (tile == null || tile.size() != 2) throw new IllegalArgumentException(resultFile.toString() + ": no model.tile_size")
if (result.verdict != null && result.verdict.decision != "apply")
	IJ.log("Overlap Lens: warning: the verdict of " + resultFile + " is \"" + result.verdict.decision + "\", not \"apply\": " + (result.verdict.next_step ?: "see its report.html"))

def front = Display.getFront()
if (front == null) throw new IllegalStateException("Overlap Lens: open the TrakEM2 project to correct and bring its display to the front")
def project = front.getProject()
def layerSet = front.getLayerSet()

def toCorrect = [], linked = [], otherSize = [], withLens = []
for (layer in layerSet.getLayers()) {
	for (Patch p in layer.getDisplayables(Patch.class)) {
		if (sameSizeOnly && (p.getOWidth() != (tile[0] as int) || p.getOHeight() != (tile[1] as int))) { otherSize << p; continue }
		if (p.isLinked()) { linked << p; continue }
		if (leaves(p.getCoordinateTransform()).any { isLens(it) }) withLens << p
		toCorrect << p
	}
}
def names = { list -> list.take(10).collect { "#" + it.getId() + " (" + it.getTitle() + ")" }.join(", ") + (list.size() > 10 ? " and " + (list.size() - 10) + " more" : "") }
if (!withLens.isEmpty() && existing == "refuse")
	throw new IllegalStateException("Overlap Lens: " + withLens.size() + " patches already have a lens correction: " + names(withLens) +
		"; nothing was changed. Run again with \"replace\" to swap it for this model, or \"append\" to add this one after it")
if (toCorrect.isEmpty())
	throw new IllegalStateException("Overlap Lens: no patch to correct in " + project + " (" + otherSize.size() + " of another size than " + tile[0] + " x " + tile[1] + ", " + linked.size() + " linked)")

def newCorrection = {
	def ct = new NonLinearTransform()
	ct.init(nlt.data as String)
	ct
}
// one undo step: the state before, then the state after (as TrakEM2's own transform commands record it)
layerSet.addTransformStepWithData(toCorrect)
def futures = []
for (Patch p in toCorrect) {
	def old = p.getCoordinateTransform() // a copy, or null
	if (existing == "replace" && leaves(old).any { isLens(it) }) {
		def kept = [], swapped = false
		for (ct in leaves(old)) {
			if (!isLens(ct)) kept << ct
			else if (!swapped) { kept << newCorrection(); swapped = true }
		}
		def ct
		if (kept.size() == 1) ct = kept[0]
		else {
			ct = new mpicbg.trakem2.transform.CoordinateTransformList()
			kept.each { ct.add(it) }
		}
		p.setCoordinateTransform(ct)
	} else {
		p.appendCoordinateTransform(newCorrection()) // sets it when the patch has none; else after the existing
	}
	futures << p.updateMipMaps()
}
futures.each { it.get() }
layerSet.addTransformStepWithData(toCorrect)
Display.repaint()

IJ.log("Overlap Lens: corrected " + toCorrect.size() + " patches of " + project + (withLens.isEmpty() ? "" : " (" + withLens.size() + " lens corrections " + (existing == "replace" ? "replaced" : "appended to") + ")"))
if (!linked.isEmpty()) IJ.log("Overlap Lens: skipped " + linked.size() + " linked patches (TrakEM2 gives linked images no coordinate transform; unlink them first): " + names(linked))
if (!otherSize.isEmpty()) IJ.log("Overlap Lens: skipped " + otherSize.size() + " patches of another size than " + tile[0] + " x " + tile[1] + ": " + names(otherSize))
IJ.log("Overlap Lens: Undo (Ctrl+Z in the display) takes it back; save the project now (File > Save as..., preferably under a new name).")
