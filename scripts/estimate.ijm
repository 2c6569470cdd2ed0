// Overlap Lens: estimate the lens distortion of a TrakEM2 project from a Fiji macro.
// Installed as Fiji.app/scripts/Plugins/Overlap_Lens/Estimate_Lens_Distortion_Macro.ijm (menu: Plugins >
// Overlap Lens > Estimate Lens Distortion Macro); from a checkout this file is scripts/estimate.ijm. Run it
// from the menu, from Fiji's script editor (language: IJ1 Macro), or headless:
//   ImageJ-linux64 --headless -batch /path/to/Fiji.app/scripts/Plugins/Overlap_Lens/Estimate_Lens_Distortion_Macro.ijm "/data/project.xml,/data/lens-out"
// (-batch exits 1 when the estimate fails; docs/macro.md says how a pipeline sees a failure).
// Every parameter is given (the command line's defaults), so the result never depends on values last
// typed into the dialog; change them here (the method report's own path: model=division tilemodel=translation). A failed run leaves no result.json in the output folder
// (error.txt says why): this macro checks for a result.json written by this run and stops with the reason.
args = split(getArgument(), ",");
if (args.length < 2) {
	project = File.openDialog("TrakEM2 project (.xml)");
	out = getDirectory("Output folder");
} else {
	project = args[0];
	out = args[1];
}
if (!endsWith(out, File.separator)) out = out + File.separator;
started = getTime();
run("Estimate Lens Distortion...", "project=[" + project + "] out=[" + out + "]" +
	" tiles=[] layer=[] model=auto threads=0 offsettolerance=50 tilemodel=auto upsample=false" +
	" contrastthreshold=0.04 features=overlaplens norm=200 window=10 degree=5 objective=reprojection regularizer=none lambda=1" +
	" analysiswindow=59 sweepdx=[] sweepdy=[] folds=5 seed=1 prior=[]");
// File.lastModified is in ms, getTime too; a second of slack for file systems with coarse times
if (!File.exists(out + "result.json") || File.lastModified(out + "result.json") < started - 1000) {
	why = "see the Log window";
	if (File.exists(out + "error.txt") && File.lastModified(out + "error.txt") >= started - 1000)
		why = File.openAsString(out + "error.txt");
	exit("Overlap Lens: estimate failed: " + why);
}
print("Overlap Lens: see " + out + "report.html");
