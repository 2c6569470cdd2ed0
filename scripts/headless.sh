#!/usr/bin/env bash
# Overlap Lens in a headless Fiji (no display needed), e.g. on a cluster node:
#   scripts/headless.sh /path/to/Fiji.app/ImageJ-linux64 project.xml out-dir [corrected.xml]
# Estimates the distortion, then applies it to the whole project (every patch of the camera's size).
set -euo pipefail
fiji=${1:?path to the Fiji launcher (ImageJ-linux64)}
project=${2:?TrakEM2 project .xml}
out=${3:?output folder}
corrected=${4:-$out/corrected-all-layers.xml}
"$fiji" --headless --console --run "Estimate Lens Distortion..." \
	"project=\"$project\",outputDir=\"$out\",model=\"division\",objective=\"reprojection\""
"$fiji" --headless --console --run "Apply Lens Correction to TrakEM2 Project..." \
	"project=\"$project\",model=\"$out/result.json\",output=\"$corrected\""
echo "corrected project: $corrected (open it in TrakEM2; previews are regenerated)"
