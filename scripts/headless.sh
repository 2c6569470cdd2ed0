#!/usr/bin/env bash
# Overlap Lens in a headless Fiji (no display needed), e.g. on a cluster node:
#   scripts/headless.sh /path/to/Fiji.app/ImageJ-linux64 project.xml out-dir [name=value ...]
# Runs Estimate Lens Distortion on project.xml into out-dir, which then holds result.json, report.html and
# corrected.xml (the project with the correction in every patch of the camera's tile size, all layers).
# Every estimate parameter is passed, with the command line's defaults unless given as name=value
# (Fiji parameter names: tiles=0,1,2,3 layer=0 offsetTolerance=100 threads=8 ...), so the result never
# depends on values last typed into a Fiji dialog.
#
# Fiji exits 0 even when a command fails, so success is decided here: estimate succeeded when out-dir has a
# result.json and a corrected.xml written by this run (a failed run leaves neither, and error.txt says why).
# Exit status: 0 success (the verdict and the corrected project are printed), 1 estimate failed, 64 usage.
set -uo pipefail
usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 64; }
[ $# -ge 3 ] || usage
fiji=$1 project=$2 out=$3
shift 3
if [ $# -gt 0 ] && [[ $1 != *=* ]]; then
	echo "headless.sh: '$1' is not name=value; estimate writes out-dir/corrected.xml itself (a project of another" \
		"camera: Plugins > Transform > Overlap Lens > Apply Lens Correction to TrakEM2 Project...)" >&2
	exit 64
fi
[ -x "$fiji" ] || { echo "headless.sh: $fiji is not an executable Fiji launcher" >&2; exit 64; }
[ -f "$project" ] || { echo "headless.sh: $project: no such project" >&2; exit 64; }
abs() { case $1 in /*) printf '%s' "$1" ;; *) printf '%s/%s' "$PWD" "$1" ;; esac; }
project=$(abs "$project") out=$(abs "$out")
corrected=$out/corrected.xml

# the command line's defaults (EstimateLensDistortionCommandTest checks this list against EstimateOptions)
declare -A p=([tiles]="" [layer]="" [model]=auto [threads]=0 [offsetTolerance]=50 [tileModel]=auto
	[upsample]=false [contrastThreshold]=0.04 [features]=overlaplens [norm]=200 [window]=10 [degree]=5 [objective]=reprojection
	[regularizer]=none [lambda]=1 [analysisWindow]=59 [sweepDx]="" [sweepDy]="" [folds]=5 [seed]=1
	[prior]="")
for kv in "$@"; do
	name=${kv%%=*}
	[[ $kv == *=* && -v "p[$name]" ]] || { echo "headless.sh: unknown estimate parameter '$kv' (one of: ${!p[*]})" >&2; exit 64; }
	p[$name]=${kv#*=}
done
args="project=\"$project\",out=\"$out\""
for name in "${!p[@]}"; do args+=",$name=\"${p[$name]}\""; done

marker=$(mktemp)
trap 'rm -f "$marker"' EXIT
log=$(mktemp)
trap 'rm -f "$marker" "$log"' EXIT
"$fiji" --headless --console --run "Estimate Lens Distortion..." "$args" 2>&1 | tee "$log"
if [ ! -f "$out/result.json" ] || [ ! "$out/result.json" -nt "$marker" ]; then
	if [ -f "$out/error.txt" ] && [ "$out/error.txt" -nt "$marker" ]; then
		echo "headless.sh: estimate failed: $(head -n 1 "$out/error.txt")" >&2
	else
		echo "headless.sh: estimate failed: $(grep -m 1 'Overlap Lens: ' "$log" || echo 'no result.json; see the log above')" >&2
	fi
	exit 1
fi
if [ ! -f "$corrected" ] || [ ! "$corrected" -nt "$marker" ]; then
	echo "headless.sh: estimate wrote result.json but no corrected.xml; see the log above" >&2
	exit 1
fi
echo "verdict: $(grep -m 1 -o '"decision": *"[a-z_]*"' "$out/result.json" || echo unknown)"
echo "corrected project: $corrected (open it in TrakEM2; previews are regenerated)"
