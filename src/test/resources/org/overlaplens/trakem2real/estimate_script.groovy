// Driver (child JVM, real TrakEM2 under Xvfb, a real Display): the shipped estimate script run as Fiji runs it on
// the project as it is open (one patch moved in the display first, so the script must use the open project's
// positions, not the file's), then one undo step.
// args: project.xml, the installed estimate script, the output folder, the answer file.
import groovy.json.JsonOutput
import ini.trakem2.ControlWindow
import ini.trakem2.Project
import ini.trakem2.display.Display
import ini.trakem2.display.Patch
import org.overlaplens.trakem2real.FijiScript

def projectFile = args[0], script = new File(args[1]), out = args[2], answerFile = new File(args[3])
def answer = [:]
ControlWindow.setGUIEnabled(true)
def project = Project.openFSProject(projectFile, true)
for (int i = 0; i < 100 && Display.getFront() == null; i++) Thread.sleep(100)
answer.front_display = Display.getFront()?.getClass()?.getName()
def layerSet = project.getRootLayerSet()
def patches = layerSet.getLayers().get(0).getDisplayables(Patch.class)
// moved in the open project only: 2 px right, 1 px down
patches[1].translate(2, 1)
def state = { -> patches.collect { p -> [oid: p.getId() as String, title: p.getTitle(), x: p.getAffineTransform().getTranslateX(), y: p.getAffineTransform().getTranslateY(),
	cts: p.getCoordinateTransform() == null ? [] : [[class: p.getCoordinateTransform().getClass().getName(), data: p.getCoordinateTransform().toDataString()]]] } }
answer.before = state()
try {
	FijiScript.run(script, [outDir: out, then: "apply when the verdict is apply", existing: "refuse", threads: "2"])
} catch (Throwable t) {
	answer.error = t.toString()
}
answer.after = state()
answer.can_undo = layerSet.canUndo()
answer.undo = layerSet.undoOneStep()
answer.undone = state()
// a second run on the corrected layer (redo it first) must refuse: its patches have a transform now
layerSet.redoOneStep()
try {
	FijiScript.run(script, [outDir: out + "-again", then: "only estimate", existing: "refuse", threads: "2"])
} catch (Throwable t) {
	answer.second_error = t.getMessage()
}
answerFile.text = JsonOutput.toJson(answer)
// halt: TrakEM2's shutdown hook would ask, in a modal dialog, whether to save the changed project
Runtime.getRuntime().halt(0)
