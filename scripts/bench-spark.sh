#!/usr/bin/env bash
# Time per layer of estimate --all-layers over many layers of 2x2 synthetic montages: one machine (the
# single-machine pipeline, layer after layer, in one JVM) vs the Spark job on local[2] vs the Spark job on a
# standalone cluster of 2 Workers x 1 core started from the jar (scripts/spark-cluster.sh). Wall time includes
# Spark's start-up. The layers cycle through DISTINCT rendered montages (rendering 100 montages would
# dominate the benchmark); every layer is estimated on its own all the same. The layers at z in CHANGED
# (default: 3 in the middle of the stack, a camera refocused mid-dataset) are rendered through another lens
# (K x 1.5, centre 60 px to the right; LayeredProject); per backend the script prints the layers flagged
# (result.json's layers_differing) against those: found, missed, false alarms.
# Usage: scripts/bench-spark.sh [LAYERS (100)] [TILE_PX (1024)] [DISTINCT (4)] [CHANGED (e.g. 49-51; "" none)]
#   after: mvn -B install -DskipTests; cd spark && mvn -B package (test classes and the jar)
set -euo pipefail
cd "$(dirname "$0")/.."
LAYERS=${1:-100}
TILE=${2:-1024}
DISTINCT=${3:-4}
CHANGED=${4-$((LAYERS / 2 - 1))-$((LAYERS / 2 + 1))}
SPARK_JAR=spark/target/overlap-lens-spark.jar
for f in "$SPARK_JAR" spark/target/test-classes/org/overlaplens/spark/SparkBenchmark.class; do
	[ -e "$f" ] || { echo "missing $f: build first (mvn -B install -DskipTests; cd spark && mvn -B package)" >&2; exit 2; }
done
. scripts/spark-cluster.sh
W=$(mktemp -d "${TMPDIR:-/tmp}/overlaplens-bench-spark.XXXXXX")
trap 'stop_spark_cluster; echo "work folder: $W"' EXIT
CP="spark/target/test-classes:$SPARK_JAR"
echo "== $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $LAYERS layers of 2x2 x $TILE px ($DISTINCT distinct montages), changed lens at z ${CHANGED:-(none)}"
P=$(java -cp "$CP" org.overlaplens.spark.LayeredProject "$W/data" "$LAYERS" "$TILE" "$DISTINCT" "$CHANGED")
flagged() { # flagged NAME OUT: result.json's layers_differing against data/changed_layers.txt
	python3 - "$1" "$2/result.json" "$W/data/changed_layers.txt" <<'PY'
import json, sys
name, result, truth = sys.argv[1:]
flagged = {int(z) for z in json.load(open(result))["layers_differing"]}
changed = {int(l) for l in open(truth) if l.strip()}
f = lambda s: ",".join(map(str, sorted(s))) or "-"
print("   %s flagged: %d found (%s), %d missed (%s), %d false alarms (%s)" % (name, len(flagged & changed),
	f(flagged & changed), len(changed - flagged), f(changed - flagged), len(flagged - changed), f(flagged - changed)))
PY
}
bench() { # bench MODE OUT
	java -Xmx2g -Djava.awt.headless=true "${SPARK_OPENS[@]}" -Dspark.executor.memory=1g -cp "$CP" \
		org.overlaplens.spark.SparkBenchmark "$1" "$P" "$2" "$LAYERS"
}
bench one "$W/one"
flagged "one machine" "$W/one"
echo "   (load $(cut -d' ' -f1-3 /proc/loadavg))"
bench 'local[2]' "$W/local2"
flagged "local[2]" "$W/local2"
echo "   (load $(cut -d' ' -f1-3 /proc/loadavg))"
start_spark_cluster "$W" 2 1 1g >/dev/null
bench "$SPARK_MASTER_URL" "$W/cluster"
flagged "cluster" "$W/cluster"
echo "   (load $(cut -d' ' -f1-3 /proc/loadavg))"
for d in local2 cluster; do
	for f in result.json lens_by_layer.csv; do
		cmp -s "$W/one/$f" "$W/$d/$f" && echo "pooled $f of $d: same as one machine" ||
			echo "pooled $f of $d: DIFFERS from one machine"
	done
done
