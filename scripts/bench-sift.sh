#!/usr/bin/env bash
# Times OverlapLens SIFT on a full-resolution, EM-like 1200 x 12288 overlap strip (procedural, seeded)
# with 1 and 2 threads, BoofCV's SIFT and mpicbg's SIFT (--features mpicbg's adapter, 1 thread) on the same
# strip, printing seconds, features and peak heap. Our SIFT runs in a JVM capped at 1.5 GB of heap (the goal),
# BoofCV and mpicbg in ones with 4 GB. Then ours against mpicbg's on a pair of strips of QW x QH px whose
# second is the first's texture shifted by (2.37, -1.62) px: features, matches (the report's w = 10, t = 200),
# correct matches (< 1 px) and their localisation error, time (a markdown table).
# Usage: scripts/bench-sift.sh [WIDTH HEIGHT]   (offline Maven build of the test classes first)
#   EM=path/to/image.png  use a real EM image, mirror-tiled, instead of the procedural specimen (timings only)
#   PROFILE=true          print CPU time per stage (the calling thread's: meaningful with 1 thread)
#   MPICBG=path/to/mpicbg.jar  (default ../shared/trakem2/jars/mpicbg.jar; mpicbg is skipped when absent)
#   QW, QH                size of the quality strips (default 1200 x 3072); ONLY=quality skips the timings
set -euo pipefail
cd "$(dirname "$0")/.."
W=${1:-1200}
H=${2:-12288}
MPICBG=${MPICBG:-../shared/trakem2/jars/mpicbg.jar}
mvn -B -o -q test-compile
mvn -B -o -q dependency:build-classpath -Dmdep.includeScope=test -Dmdep.outputFile=target/bench-classpath.txt >/dev/null
CP="target/classes:target/test-classes:$(cat target/bench-classpath.txt)"
MCP="$CP"
if [ -f "$MPICBG" ]; then MCP="$CP:$MPICBG"; else echo "# mpicbg: $MPICBG is absent; its rows are skipped"; fi
EMOPT=()
if [ -n "${EM:-}" ]; then EMOPT=(-Doverlaplens.bench.em="$EM"); fi
if [ "${ONLY:-}" != quality ]; then
	echo "== OverlapLens SIFT (-Xmx1500m), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
	java -Xmx1500m "${EMOPT[@]}" -Doverlaplens.sift.profile="${PROFILE:-false}" -cp "$CP" org.overlaplens.sift.SiftBenchmark "$W" "$H" ours
	echo "== BoofCV SIFT (-Xmx4g), load $(cut -d' ' -f1-3 /proc/loadavg)"
	java -Xmx4g "${EMOPT[@]}" -cp "$CP" org.overlaplens.sift.SiftBenchmark "$W" "$H" boof
	echo "== mpicbg SIFT (-Xmx4g), load $(cut -d' ' -f1-3 /proc/loadavg)"
	java -Xmx4g "${EMOPT[@]}" -cp "$MCP" org.overlaplens.sift.SiftBenchmark "$W" "$H" mpicbg
fi
echo "== ours against mpicbg's on shifted strips (-Xmx4g), load $(cut -d' ' -f1-3 /proc/loadavg)"
java -Xmx4g -cp "$MCP" org.overlaplens.sift.SiftBenchmark "${QW:-1200}" "${QH:-3072}" quality
