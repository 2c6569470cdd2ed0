#@ File (label = "Overlap Lens result.json", style = "open") resultFile
#@ Boolean (label = "Only patches of the model's tile size", value = true) sameSizeOnly
/*
 * Overlap Lens: apply a result.json to the TrakEM2 project that is open in Fiji, with TrakEM2's own API.
 * Needs Fiji with TrakEM2 (TrakEM2_.jar, which provides lenscorrection.NonLinearTransform).
 * Open it in Fiji's script editor (language: Groovy) with the project open, and run.
 * Appends the fitted NonLinearTransform to every patch of every layer, then regenerates the mipmaps.
 * Save the project afterwards (File > Save) - preferably under a new name.
 */
import groovy.json.JsonSlurper
import ini.trakem2.Project
import ini.trakem2.display.Display
import ini.trakem2.display.Patch
import lenscorrection.NonLinearTransform

def result = new JsonSlurper().parse(resultFile)
def nlt = result?.nonlinear_transform
if (nlt == null || nlt.data == null) throw new IllegalArgumentException(resultFile.toString() + ": no nonlinear_transform.data")
def tile = result.model.tile_size
def projects = Project.getProjects()
if (projects.isEmpty()) throw new IllegalStateException("open a TrakEM2 project first")
def project = projects.get(0)
int corrected = 0, skipped = 0
for (layer in project.getRootLayerSet().getLayers()) {
	for (Patch p in layer.getDisplayables(Patch.class)) {
		if (sameSizeOnly && (p.getOWidth() != (tile[0] as int) || p.getOHeight() != (tile[1] as int))) {
			skipped++
			continue
		}
		def ct = new NonLinearTransform()
		ct.init(nlt.data as String)
		p.appendCoordinateTransform(ct)
		p.updateMipMaps()
		corrected++
	}
}
Display.repaint()
println "Overlap Lens: corrected $corrected patches, skipped $skipped of another size; save the project now."
