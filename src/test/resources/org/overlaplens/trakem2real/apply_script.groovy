// Driver (child JVM, real TrakEM2 under Xvfb, a real Display): the shipped apply script run as Fiji runs it,
// its #@ parameters bound by FijiScript, its code unchanged.
// args: project.xml, result.json, a second result.json (another model), the installed script, the answer file.
import groovy.json.JsonOutput
import ij.IJ
import ini.trakem2.ControlWindow
import ini.trakem2.Project
import ini.trakem2.display.DLabel
import ini.trakem2.display.Display
import ini.trakem2.display.Patch
import org.overlaplens.trakem2real.FijiScript

def projectFile = args[0], result1 = args[1], result2 = args[2], script = new File(args[3]), answerFile = new File(args[4])
def answer = [:]
ControlWindow.setGUIEnabled(true)
def project = Project.openFSProject(projectFile, true)
// the project opens with its display; wait until it is the front one
for (int i = 0; i < 100 && Display.getFront() == null; i++) Thread.sleep(100)
answer.front_display = Display.getFront()?.getClass()?.getName()
def layerSet = project.getRootLayerSet()
def layer = layerSet.getLayers().get(0)
def patches = layer.getDisplayables(Patch.class).sort { it.getId() }
answer.oids = patches.collect { it.getId() as String }

// the last patch is linked to a label (as an image linked to segmentations); the second gets a translation first
def label = new DLabel(project, "a segmentation", 700, 700)
layer.add(label)
patches[3].link(label)
def shift = new mpicbg.trakem2.transform.TranslationModel2D()
shift.init("1.5 -2.0")
patches[1].setCoordinateTransform(shift)
patches.each { it.updateMipMaps().get() }

def leaves
leaves = { ct -> ct == null ? [] : ct.getClass().getName().endsWith("CoordinateTransformList") ?
	ct.getList(null).collectMany { leaves(it) } : [ct] }
def loader = project.getLoader()
def mipmapFiles = { ->
	def files = [:]
	def folder = new File(loader.getMipMapsFolder())
	if (folder.isDirectory()) folder.eachFileRecurse { if (it.isFile() && !it.getName().startsWith(".")) files[folder.toPath().relativize(it.toPath()).toString()] = it.bytes.encodeHex().toString().md5() }
	files
}
def state = { ->
	patches.collect { p ->
		double[] q = [100, 200]
		p.getFullCoordinateTransform().applyInPlace(q)
		[oid: p.getId() as String, cts: leaves(p.getCoordinateTransform()).collect { [class: it.getClass().getName(), data: it.toDataString()] },
			at: p.getAffineTransform().toString(), world: [q[0], q[1]]]
	}
}
def run = { String existing, String result ->
	try {
		FijiScript.run(script, [resultFile: result, existing: existing, sameSizeOnly: "true"])
		return null
	} catch (Throwable t) {
		return t.getClass().getName() + ": " + t.getMessage()
	}
}

def steps = []
def step = { String name, String existing, String result ->
	def before = mipmapFiles()
	def error = run(existing, result)
	def after = mipmapFiles()
	steps << [name: name, existing: existing, error: error, state: state(), mipmaps_changed: after.findAll { k, v -> before[k] != v }.keySet().toList().sort(),
		mipmap_files: after.size(), can_undo: layerSet.canUndo()]
}
steps << [name: "start", state: state()]
step("first", "refuse", result1)
step("refuse again", "refuse", result2)
step("replace", "replace", result2)
step("append", "append", result1)
answer.undo = layerSet.undoOneStep()
steps << [name: "undo", state: state()]
answer.steps = steps
answer.log = IJ.getLog()
answer.patch_titles = patches.collect { it.getTitle() }
answerFile.text = JsonOutput.toJson(answer)
// halt: TrakEM2's shutdown hook would ask, in a modal dialog, whether to save the changed project
Runtime.getRuntime().halt(0)
