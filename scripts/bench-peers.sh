#!/usr/bin/env bash
# The published peer (issue 26 item 3): TrakEM2's own lens correction (lenscorrection.DistortionCorrectionTask.run,
# the code behind TrakEM2's "Lens correction" on a selection, driven without its dialogs by
# scripts/peers/TrakEM2LensCorrection.java in a child JVM on ../shared/trakem2's jars and the Maven Central
# artifacts its README lists) against ours (estimate with its default model, --model auto, and --features mpicbg:
# mpicbg's SIFT with our matching and fit) on the same
# montages: synth's radial ground truth (its default 2x2 and division model) and bench-fields' real-field
# geometries (3x3 @ 20%, the report's 2x2 @ 10%, and 3x3 @ 50%, nearer the calibration series TrakEM2's lens
# correction was made for; synth --distortion calibrations.json#N). Each correction is judged
# over the whole tile against the known field modulo an affine (bench-fields' FieldError, 41 x 41 grid); prints one
# CSV line per correction and a markdown table (whole-tile rms / max px, wall / CPU seconds, one thread each).
#   scripts/bench-peers.sh [cases=radial,3x3-20,2x2-10,3x3-50] [calibrations=2] [tile=1280x1080]
#   TRAKEM2=false  our rows only (e.g. ours against ours --features mpicbg without the slow TrakEM2 runs)
#   MAX_OCTAVE=N  TrakEM2's SIFT size limit (default: its own, printed in the note: 1600 px in ../shared's build)
#   CONFIGS='|dimension=3|lambda=0.1'  TrakEM2 runs per montage, '|'-separated, each the driver's KEY=VALUE
#                 overrides of its dialog's defaults (empty: the defaults; see scripts/peers/TrakEM2LensCorrection.java)
#                 '|multipleHypotheses=false dimension=3' adds the best setting found (docs/benchmarks-peers.md)
#   OURS=all|auto|none  which of our rows (default all)
#   TEXTURE=DIR   synth --texture DIR for every montage (real EM texture, e.g. ../shared/data/isbi2012-sstem)
# Skips when ../shared/trakem2 is absent. Defaults (7 montages, 1280x1080) took 25 min on 2 cores at load 15-20 (the TrakEM2 runs most of it).
set -euo pipefail
cd "$(dirname "$0")/.."
JARS=../shared/trakem2/jars
if [ ! -f "$JARS/TrakEM2.jar" ]; then echo "# skipped: $JARS is absent (a real TrakEM2 for benchmarks)"; exit 0; fi
M2=${M2:-$HOME/.m2/repository}
PEERCP="$(ls "$JARS"/*.jar | tr '\n' ':')"
for a in net/imagej/ij/1.54p/ij-1.54p gov/nist/math/jama/1.0.3/jama-1.0.3 net/imglib2/imglib2/7.1.4/imglib2-7.1.4 \
	commons-codec/commons-codec/1.15/commons-codec-1.15 org/ejml/ejml-core/0.43.1/ejml-core-0.43.1 \
	org/ejml/ejml-ddense/0.43.1/ejml-ddense-0.43.1 org/slf4j/slf4j-api/1.7.36/slf4j-api-1.7.36 \
	org/jfree/jfreechart/1.5.3/jfreechart-1.5.3 org/jogamp/java3d/vecmath/1.7.2/vecmath-1.7.2 \
	org/jogamp/java3d/java3d-core/1.7.2/java3d-core-1.7.2; do
	[ -f "$M2/$a.jar" ] || { echo "bench-peers.sh: $M2/$a.jar is missing (mvn dependency:get -Dartifact=...)" >&2; exit 1; }
	PEERCP+="$M2/$a.jar:"
done
mvn -B -o -q test-compile
mvn -B -o -q dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile=target/bench-classpath.txt >/dev/null
# mpicbg.jar also on ours: the row "ours --features mpicbg" (mpicbg's SIFT, then our matching and fit)
CP="target/classes:target/test-classes:$(cat target/bench-classpath.txt):$JARS/mpicbg.jar"
OPT=(-Dpeers.trakem2="${TRAKEM2:-true}")
if [ -n "${MAX_OCTAVE:-}" ]; then OPT+=(-Dpeers.maxOctaveSize="$MAX_OCTAVE"); fi
if [ -n "${CONFIGS:-}" ]; then OPT+=(-Dpeers.trakem2.configs="$CONFIGS"); fi
if [ -n "${OURS:-}" ]; then OPT+=(-Dpeers.ours="$OURS"); fi
if [ -n "${TEXTURE:-}" ]; then OPT+=(-Dbench.texture="$TEXTURE"); fi
exec java -Xmx3g -Djava.awt.headless=true -Dpeers.classpath="$PEERCP" -Dpeers.java="$(command -v java)" \
	-Dpeers.source=scripts/peers/TrakEM2LensCorrection.java "${OPT[@]}" -cp "$CP" org.overlaplens.testmontage.BenchPeers "$@"
