#!/usr/bin/env bash
# Times OverlapLens SIFT on a full-resolution, EM-like 1200 x 12288 overlap strip (procedural, seeded)
# with 1 and 2 threads, and BoofCV's SIFT on the same strip, printing seconds, features and peak heap.
# Our SIFT runs in a JVM capped at 1.5 GB of heap (the goal), BoofCV in one with 4 GB.
# Usage: scripts/bench-sift.sh [WIDTH HEIGHT]   (offline Maven build of the test classes first)
#   EM=path/to/image.png  use a real EM image, mirror-tiled, instead of the procedural specimen
#   PROFILE=true          print CPU time per stage (the calling thread's: meaningful with 1 thread)
set -euo pipefail
cd "$(dirname "$0")/.."
W=${1:-1200}
H=${2:-12288}
mvn -B -o -q test-compile
mvn -B -o -q dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile=target/bench-classpath.txt >/dev/null
CP="target/classes:target/test-classes:$(cat target/bench-classpath.txt)"
echo "== OverlapLens SIFT (-Xmx1500m), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
EMOPT=()
if [ -n "${EM:-}" ]; then EMOPT=(-Doverlaplens.bench.em="$EM"); fi
java -Xmx1500m "${EMOPT[@]}" -Doverlaplens.sift.profile="${PROFILE:-false}" -cp "$CP" org.overlaplens.sift.SiftBenchmark "$W" "$H" ours
echo "== BoofCV SIFT (-Xmx4g), load $(cut -d' ' -f1-3 /proc/loadavg)"
java -Xmx4g "${EMOPT[@]}" -cp "$CP" org.overlaplens.sift.SiftBenchmark "$W" "$H" boof
