#!/usr/bin/env bash
# Time per layer of estimate --all-layers over many layers of 2x2 synthetic montages: one machine (the
# single-machine pipeline, layer after layer, in one JVM) vs the Spark job on local[2] vs the Spark job on a
# standalone cluster of 2 Workers x 1 core started from the jar (scripts/spark-cluster.sh). Wall time includes
# Spark's start-up. The layers cycle through DISTINCT rendered montages (rendering 100 montages would
# dominate the benchmark); every layer is estimated on its own all the same. The lens is one camera
# throughout (flagging changed layers is not part of this job).
# Usage: scripts/bench-spark.sh [LAYERS (100)] [TILE_PX (1024)] [DISTINCT (4)]
#   after: mvn -B install -DskipTests; cd spark && mvn -B package (test classes and the jar)
set -euo pipefail
cd "$(dirname "$0")/.."
LAYERS=${1:-100}
TILE=${2:-1024}
DISTINCT=${3:-4}
SPARK_JAR=spark/target/overlap-lens-spark.jar
for f in "$SPARK_JAR" spark/target/test-classes/org/overlaplens/spark/SparkBenchmark.class; do
	[ -e "$f" ] || { echo "missing $f: build first (mvn -B install -DskipTests; cd spark && mvn -B package)" >&2; exit 2; }
done
. scripts/spark-cluster.sh
W=$(mktemp -d "${TMPDIR:-/tmp}/overlaplens-bench-spark.XXXXXX")
trap 'stop_spark_cluster; echo "work folder: $W"' EXIT
CP="spark/target/test-classes:$SPARK_JAR"
echo "== $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $LAYERS layers of 2x2 x $TILE px ($DISTINCT distinct montages)"
P=$(java -cp "$CP" org.overlaplens.spark.LayeredProject "$W/data" "$LAYERS" "$TILE" "$DISTINCT")
bench() { # bench MODE OUT
	java -Xmx2g -Djava.awt.headless=true "${SPARK_OPENS[@]}" -Dspark.executor.memory=1g -cp "$CP" \
		org.overlaplens.spark.SparkBenchmark "$1" "$P" "$2" "$LAYERS"
}
bench one "$W/one"
echo "   (load $(cut -d' ' -f1-3 /proc/loadavg))"
bench 'local[2]' "$W/local2"
echo "   (load $(cut -d' ' -f1-3 /proc/loadavg))"
start_spark_cluster "$W" 2 1 1g >/dev/null
bench "$SPARK_MASTER_URL" "$W/cluster"
echo "   (load $(cut -d' ' -f1-3 /proc/loadavg))"
for d in local2 cluster; do
	cmp -s "$W/one/result.json" "$W/$d/result.json" && echo "pooled result.json of $d: same as one machine" ||
		echo "pooled result.json of $d: DIFFERS from one machine"
done
