// Driver (child JVM, real TrakEM2, headless): what a TrakEM2 user does with the projects of one test.
// args: raw project.xml, corrected.xml, a work folder, the answer file (JSON).
// 1. opens the raw project and saves it with TrakEM2 itself (the input of the test's `apply`);
// 2. opens corrected.xml: each patch's transforms and TrakEM2's mapping of a grid of its pixels, mipmaps,
//    createTransformedImage; saves it under a new name and reopens that: the mapping again.
import groovy.json.JsonOutput
import ini.trakem2.ControlWindow
import ini.trakem2.Project
import ini.trakem2.display.Patch

ControlWindow.setGUIEnabled(false)
def raw = args[0], corrected = args[1], work = new File(args[2]), answerFile = new File(args[3])
def answer = [:]

def leaves
leaves = { ct -> ct == null ? [] : ct.getClass().getName().endsWith("CoordinateTransformList") ?
	ct.getList(null).collectMany { leaves(it) } : [ct] }

// each patch: oid, size, its transforms' classes and data, the affine, and TrakEM2's own image -> world mapping
def describe = { Project project ->
	def patches = []
	for (layer in project.getRootLayerSet().getLayers()) for (Patch p in layer.getDisplayables(Patch.class)) {
		def full = p.getFullCoordinateTransform()
		def samples = []
		for (int i = 0; i <= 4; i++) for (int j = 0; j <= 4; j++) {
			double[] q = [i * (p.getOWidth() - 1) / 4.0, j * (p.getOHeight() - 1) / 4.0]
			double[] w = q.clone()
			full.applyInPlace(w)
			samples << [q[0], q[1], w[0], w[1]]
		}
		def at = p.getAffineTransform()
		def box = p.getCoordinateTransformBoundingBox()
		patches << [oid: p.getId() as String, title: p.getTitle(), z: layer.getZ(), o_width: p.getOWidth(), o_height: p.getOHeight(),
			cts: leaves(p.getCoordinateTransform()).collect { [class: it.getClass().getName(), data: it.toDataString()] },
			affine: [at.getScaleX(), at.getShearY(), at.getShearX(), at.getScaleY(), at.getTranslateX(), at.getTranslateY()],
			box: [box.x, box.y, box.width, box.height], image_exists: new File(p.getImageFilePath()).isFile(), samples: samples]
	}
	patches
}

// 1. TrakEM2 saves the raw project itself; saveAs writes where the target exists (else into the project's folder)
def rawProject = Project.openFSProject(raw, false)
answer.raw = describe(rawProject)
def savedRaw = new File(work, "trakem2-saved.xml")
savedRaw.text = ""
answer.raw_saved_to = rawProject.saveAs(savedRaw.getAbsolutePath(), true)
rawProject.destroy()

// 2. the corrected project
def project = Project.openFSProject(corrected, false)
answer.corrected = describe(project)
def loader = project.getLoader()
def mipmaps = []
for (layer in project.getRootLayerSet().getLayers()) for (Patch p in layer.getDisplayables(Patch.class)) {
	def ok = p.updateMipMaps().get()
	def pi = p.createTransformedImage()
	def ip = pi.target
	def mask = pi.getMask()
	// mean of the transformed image inside its mask, and the share of the box the mask covers
	double sum = 0; long inside = 0
	for (int y = 0; y < ip.getHeight(); y++) for (int x = 0; x < ip.getWidth(); x++)
		if (mask == null || mask.get(x, y) > 0) { sum += ip.getf(x, y); inside++ }
	def mm = loader.fetchImage(p, 0.25)
	mipmaps << [oid: p.getId() as String, updated: ok, transformed: pi.coordinate_transformed, width: ip.getWidth(), height: ip.getHeight(),
		box: [pi.box.x, pi.box.y, pi.box.width, pi.box.height], mean_inside: inside > 0 ? sum / inside : 0, covered: inside / (double) (ip.getWidth() * ip.getHeight()),
		mipmap_quarter: mm == null || mm.image == null ? null : [mm.image.getWidth(null), mm.image.getHeight(null)]]
}
answer.mipmaps = mipmaps
answer.mipmap_files = 0
def mipmapFolder = new File(loader.getMipMapsFolder())
if (mipmapFolder.isDirectory()) mipmapFolder.eachFileRecurse { if (it.isFile()) answer.mipmap_files++ }
answer.mipmaps_folder = mipmapFolder.getAbsolutePath()
def resaved = new File(work, "corrected-resaved.xml")
resaved.text = ""
answer.resaved_to = project.saveAs(resaved.getAbsolutePath(), true)
project.destroy()
def again = Project.openFSProject(resaved.getAbsolutePath(), false)
answer.reopened = describe(again)
again.destroy()

answerFile.text = JsonOutput.toJson(answer)
System.exit(0)
