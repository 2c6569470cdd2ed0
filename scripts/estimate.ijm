// Overlap Lens: estimate the lens distortion of a TrakEM2 project from a Fiji macro.
// Run it from Fiji's script editor (language: IJ1 Macro) or headless:
//   ImageJ-linux64 --headless -macro estimate.ijm "/data/project.xml,/data/lens-out"
args = split(getArgument(), ",");
if (args.length < 2) {
	project = File.openDialog("TrakEM2 project (.xml)");
	outputDir = getDirectory("Output folder");
} else {
	project = args[0];
	outputDir = args[1];
}
run("Estimate Lens Distortion...", "project=[" + project + "] outputdir=[" + outputDir + "]" +
	" tiles=[] layer=[] norm=200 window=10 model=division objective=reprojection regularizer=none" +
	" lambda=1 tilemodel=translation sweepdx=[] sweepdy=[] threads=0");
print("Overlap Lens: see " + outputDir + File.separator + "report.html");
