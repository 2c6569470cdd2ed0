// Driver (child JVM, real TrakEM2, headless): TrakEM2's own montage ("Montage all images in this layer":
// Align.tilesFromPatches, then AlignTask.alignTiles, translation, tiles in place) of each project given, then
// TrakEM2's mapping of a grid of every patch's pixels, before ("as written") and after the montage.
// args: project files..., the answer file.
import groovy.json.JsonOutput
import ini.trakem2.ControlWindow
import ini.trakem2.Project
import ini.trakem2.display.Patch
import mpicbg.trakem2.align.Align
import mpicbg.trakem2.align.AlignTask

ControlWindow.setGUIEnabled(false)
def answer = [:]
for (String file in args.toList().subList(0, args.length - 1)) {
	def project = Project.openFSProject(file, false)
	def patches = project.getRootLayerSet().getLayers().get(0).getDisplayables(Patch.class)
	def grid = { ->
		patches.collect { Patch q ->
			def full = q.getFullCoordinateTransform()
			def samples = []
			for (int i = 0; i <= 4; i++) for (int j = 0; j <= 4; j++) {
				double[] w = [i * (q.getOWidth() - 1) / 4.0, j * (q.getOHeight() - 1) / 4.0]
				def s = [w[0], w[1]]
				full.applyInPlace(w)
				samples << s + [w[0], w[1]]
			}
			[oid: q.getId() as String, samples: samples]
		}
	}
	answer[new File(file).getName() + " as written"] = grid()
	def p = new Align.ParamOptimize()
	p.expectedModelIndex = 0 // translation
	p.desiredModelIndex = 0
	p.sift.maxOctaveSize = 512
	def tiles = [], fixed = []
	Align.tilesFromPatches(p, patches, [patches[0]], tiles, fixed)
	AlignTask.alignTiles(p, tiles, fixed, true, false, false, false, false)
	answer[new File(file).getName()] = grid()
	project.destroy()
}
new File(args[args.length - 1]).text = JsonOutput.toJson(answer)
System.exit(0)
