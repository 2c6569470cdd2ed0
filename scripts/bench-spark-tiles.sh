#!/usr/bin/env bash
# One many-tile layer (issue 32 item 3) through the Spark job on a standalone cluster on this machine (a Master
# and 2 Workers of 1 core and 1 GB, separate JVMs from the job's jar, as spark-standalone-check.sh starts them)
# beside `overlap-lens.jar estimate` on one machine, with the defaults: wall time of each and whether the two
# result.json files are the same bytes.
#   scripts/bench-spark-tiles.sh [LAYOUT=40x40] [TILE_PX=384]
# After: mvn -B install -DskipTests; cd spark && mvn -B verify. A 40x40 layer of 384 px tiles: about 10 min in all.
set -euo pipefail
cd "$(dirname "$0")/.."
LAYOUT=${1:-40x40}
TILE=${2:-384}
SPARK_JAR=spark/target/overlap-lens-spark.jar
CLI=target/overlap-lens.jar
for f in "$SPARK_JAR" "$CLI"; do
	[ -e "$f" ] || { echo "missing $f: build first (mvn -B install -DskipTests; cd spark && mvn -B verify)" >&2; exit 2; }
done
. scripts/spark-cluster.sh
W=$(mktemp -d "${TMPDIR:-/tmp}/overlaplens-spark-tiles.XXXXXX")
trap 'stop_spark_cluster; echo "work folder: $W"' EXIT
now() { date +%s.%N; }
echo "== synth $LAYOUT x $TILE px, 15% overlap"
java -jar "$CLI" synth --out "$W/data" --layout "$LAYOUT" --tile "$TILE" --overlap 0.15 >/dev/null 2>&1
t0=$(now)
java -Xmx2g -jar "$CLI" estimate "$W/data/project.xml" --out "$W/one" >"$W/one.log" 2>&1 ||
	{ tail -5 "$W/one.log" >&2; exit 1; }
t1=$(now)
start_spark_cluster "$W" 2 1 1g
t2=$(now)
java -Xmx2g -Dspark.executor.memory=1g -jar "$SPARK_JAR" --master "$SPARK_MASTER_URL" estimate \
	"$W/data/project.xml" --out "$W/cluster" >"$W/cluster.log" 2>&1 || { tail -5 "$W/cluster.log" >&2; exit 1; }
t3=$(now)
python3 - "$t0" "$t1" "$t2" "$t3" <<'PY'
import sys
t0, t1, t2, t3 = map(float, sys.argv[1:])
print("one machine: %.1f s; standalone cluster (2 workers x 1 core, driver included): %.1f s" % (t1 - t0, t3 - t2))
PY
grep -h '"decision"' "$W/one/result.json" "$W/cluster/result.json" | sed 's/^ */  verdict: /'
if cmp -s "$W/one/result.json" "$W/cluster/result.json"; then echo "result.json: the same bytes"
else echo "result.json: DIFFERENT" >&2; exit 1; fi
