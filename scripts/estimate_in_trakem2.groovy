#@ File (label = "Output folder (result.json, report.html; new, or an earlier estimate's)", style = "directory") outDir
#@ String (label = "After the estimate", choices = {"apply when the verdict is apply", "only estimate"}, value = "apply when the verdict is apply") then
#@ String (label = "Patches that already have a lens correction", choices = {"refuse", "replace", "append"}, value = "refuse") existing
#@ Integer (label = "Threads (0: all cores)", value = 0) threads
/*
 * Overlap Lens inside TrakEM2, the step before montage alignment: estimates the lens distortion from the front
 * display's layer as it is open - its patches, their image files and positions - without saving the project first,
 * shows the verdict, and (when the verdict is "apply") applies the correction to the project with the script
 * "Apply Result to Front TrakEM2 Project" beside this one: every patch of the camera's tile size in all layers,
 * one undo step (Edit > Undo, or Ctrl+Z in the display).
 * - The estimate uses the layer's patches that have no coordinate transform yet and are placed by a translation
 *   (a montage not yet aligned, or aligned by translation); others are skipped and listed. The first patch of the
 *   layer is the fixed tile. All other settings are the command line's defaults.
 * - The layer's patch list is written to outDir/front_layer.xml (image paths absolute), the input the estimate
 *   records in result.json, so `overlap-lens estimate outDir/front_layer.xml` reproduces it outside Fiji.
 * - The project file is not written: save it afterwards (File > Save as..., preferably under a new name).
 * Needs Fiji with TrakEM2 and Overlap Lens (Plugins > Overlap Lens). Press Esc to stop the estimate.
 */
import ij.IJ
import ini.trakem2.display.Display
import ini.trakem2.display.Patch
import java.util.Locale
import org.overlaplens.OverlapLensException
import org.overlaplens.pipeline.EstimateOptions
import org.overlaplens.pipeline.EstimatePipeline
import org.overlaplens.pipeline.Progress
import org.overlaplens.trakem2.TrakEM2ProjectCreator
import org.overlaplens.util.AtomicFiles

def front = Display.getFront()
if (front == null) throw new IllegalStateException("Overlap Lens: open the TrakEM2 project to correct and bring its display to the front")
def project = front.getProject()
def layer = front.getLayer()
def z = String.format(Locale.ROOT, "%s", layer.getZ())

def tiles = [], skipped = []
for (Patch p in layer.getDisplayables(Patch.class)) {
	def at = p.getAffineTransform()
	def name = "#" + p.getId() + " (" + p.getTitle() + ")"
	def file = p.getImageFilePath()
	if (p.hasCoordinateTransform()) skipped << name + " has a coordinate transform"
	else if (Math.abs(at.getScaleX() - 1) > 1e-9 || Math.abs(at.getScaleY() - 1) > 1e-9 || Math.abs(at.getShearX()) > 1e-9 || Math.abs(at.getShearY()) > 1e-9)
		skipped << name + " is placed by more than a translation"
	else if (file == null || !new File(file).isFile()) skipped << name + " has no image file (" + file + ")"
	else tiles << new TrakEM2ProjectCreator.NewPatch(p.getTitle(), new File(file).getAbsolutePath(), p.getOWidth(), p.getOHeight(),
		p.getType(), p.getMin(), p.getMax(), at.getTranslateX(), at.getTranslateY())
}
if (!skipped.isEmpty()) IJ.log("Overlap Lens: not estimated from " + skipped.size() + " patches of layer z=" + z + ": " + skipped.take(10).join("; ") + (skipped.size() > 10 ? " and " + (skipped.size() - 10) + " more" : ""))
if (tiles.size() < 2) throw new IllegalStateException("Overlap Lens: layer z=" + z + " of " + project + " has " + tiles.size() +
	" patch(es) to estimate from; it needs two or more that overlap, without a coordinate transform (estimate before any lens correction)")

def o = new EstimateOptions()
o.outDir = outDir.toPath().toAbsolutePath()
o.project = o.outDir.resolve("front_layer.xml")
if (threads > 0) o.threads = threads
java.nio.file.Files.createDirectories(o.outDir)
AtomicFiles.write(o.project, TrakEM2ProjectCreator.encode(project.toString(), tiles))
o.commandLine = ["estimate", "--out=" + o.outDir, o.project.toString()]

def progress = new Progress() {
	void stage(String stage, String message) {
		IJ.showStatus("Overlap Lens: " + message)
		IJ.log("Overlap Lens [" + stage + "] " + message)
	}
	void step(String stage, int done, int total, String message) {
		IJ.showStatus("Overlap Lens: " + message)
		IJ.showProgress(done, total)
	}
	boolean cancelled() {
		IJ.escapePressed()
	}
}
def result
try {
	result = new EstimatePipeline(o, progress).run()
} catch (OverlapLensException e) {
	throw new IllegalStateException("Overlap Lens: " + e.getMessage())
}
def verdict = result.resultJson().get("verdict")
IJ.log("Overlap Lens: verdict \"" + verdict.get("decision") + "\": " + (verdict.get("reasons") ?: []).join("; "))
IJ.log("Overlap Lens: result " + result.resultFile() + ", report " + result.report())
IJ.showStatus("Overlap Lens: verdict " + verdict.get("decision"))

if (then != "apply when the verdict is apply") return
if (verdict.get("decision") != "apply") {
	IJ.log("Overlap Lens: nothing applied; next step: " + verdict.get("next_step"))
	return
}
// the apply script beside this one in Fiji's scripts/Plugins/Overlap_Lens, run with its parameters bound
def fiji = System.getProperty("imagej.dir") ?: System.getProperty("ij.dir") ?: IJ.getDirectory("imagej")
def applyScript = new File(fiji, "scripts/Plugins/Overlap_Lens/Apply_Result_to_Front_TrakEM2_Project.groovy")
if (!applyScript.isFile()) throw new IllegalStateException("Overlap Lens: " + applyScript + " is missing (install Overlap Lens's scripts into Fiji.app); the estimate is in " + result.resultFile())
def binding = new Binding([resultFile: result.resultFile().toFile(), existing: existing, sameSizeOnly: true])
// SciJava blanks the #@ lines before Groovy sees them (to Groovy they are not code)
def code = applyScript.readLines("UTF-8").collect { it.startsWith("#@") ? "" : it }.join("\n")
new GroovyShell(this.class.classLoader, binding).evaluate(code, applyScript.getName())
