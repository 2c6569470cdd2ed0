#!/usr/bin/env bash
# The Spark job on a real standalone cluster on this machine, after `package`: a Master and two Workers
# (1 core, 1 GB each) as separate JVMs started from spark/target/overlap-lens-spark.jar, the job submitted
# with java -jar to spark://127.0.0.1:PORT (it ships its own jar), in client mode. Checks byte for byte
# against one machine:
#   1. one layer: matches.csv and result.json as `overlap-lens.jar estimate`;
#   2. --all-layers with one executor killed (kill -9) while the job runs: every layer's matches.csv and
#      result.json as `overlap-lens.jar estimate --layer Z`, and the pooled DIR/result.json and matches.csv
#      as `overlap-lens.jar estimate --all-layers` (one machine, no Spark).
# Exits non-zero on any difference. With the default 512 px tiles: 3.7 min on 2 cores at load 4-10, 8.3 min
# at load 20-27 (other jobs); 1024 px tiles: 9 min at load 20. .ci/run calls it.
# Usage: scripts/spark-standalone-check.sh [TILE_PX]   (after: mvn install -DskipTests; cd spark && mvn verify)
set -euo pipefail
cd "$(dirname "$0")/.."
TILE=${1:-512}
SPARK_JAR=spark/target/overlap-lens-spark.jar
CLI=target/overlap-lens.jar
for f in "$SPARK_JAR" "$CLI" spark/target/test-classes/org/overlaplens/spark/LayeredProject.class; do
	[ -e "$f" ] || { echo "missing $f: build first (mvn -B install -DskipTests; cd spark && mvn -B verify)" >&2; exit 2; }
done
. scripts/spark-cluster.sh
W=$(mktemp -d "${TMPDIR:-/tmp}/overlaplens-standalone.XXXXXX")
trap 'stop_spark_cluster; echo "work folder: $W"' EXIT

echo "== data: 2 layers of 2x2 x $TILE px"
P=$(java -cp "spark/target/test-classes:$SPARK_JAR" org.overlaplens.spark.LayeredProject "$W/data" 2 "$TILE" 2)

same() { # same FILE DIR_A DIR_B
	if cmp -s "$2/$1" "$3/$1"; then echo "  same $1: $3"; else echo "DIFFERENT $1: $2 vs $3" >&2; exit 1; fi
}

echo "== one machine"
java -jar "$CLI" estimate "$P" --out "$W/one" >/dev/null
for z in 0 1; do java -jar "$CLI" estimate "$P" --layer "$z" --out "$W/one-$z" >/dev/null; done
java -jar "$CLI" estimate "$P" --out "$W/local-all" --all-layers >/dev/null

start_spark_cluster "$W" 2 1 1g
JOB=(java -Dspark.executor.memory=1g -Dspark.overlaplens.executorTimeout=120 -jar "$SPARK_JAR"
	--master "$SPARK_MASTER_URL")

echo "== cluster, one layer"
"${JOB[@]}" estimate "$P" --out "$W/cluster-one" >"$W/cluster-one.log" 2>&1 || { cat "$W/cluster-one.log" >&2; exit 1; }
same matches.csv "$W/one" "$W/cluster-one"
same result.json "$W/one" "$W/cluster-one"

echo "== cluster, --all-layers, an executor killed mid-run"
"${JOB[@]}" estimate "$P" --out "$W/cluster-all" --all-layers >"$W/cluster-all.log" 2>&1 &
JOB_PID=$!
killed=
for ((t = 0; t < 3000; t++)); do
	# the first layer's features are done and cached on the executors: kill one while the pairs are joined
	# (and the other layer runs SIFT); Spark must recompute what it held
	if grep -q '^\[features' "$W/cluster-all.log" 2>/dev/null; then
		e=$(executors_of_worker 1 | head -1)
		if [ -n "$e" ]; then kill -9 "$e" && killed=$e && echo "  killed executor JVM $e of worker 1"; fi
		break
	fi
	kill -0 "$JOB_PID" 2>/dev/null || break
	sleep 0.1
done
wait "$JOB_PID" || { cat "$W/cluster-all.log" >&2; exit 1; }
[ -n "$killed" ] || { echo "no executor was killed (the job ended first?)" >&2; exit 1; }
for z in 0 1; do
	same matches.csv "$W/one-$z" "$W/cluster-all/layer-$z"
	same result.json "$W/one-$z" "$W/cluster-all/layer-$z"
done
same matches.csv "$W/local-all" "$W/cluster-all"
same result.json "$W/local-all" "$W/cluster-all"
# the driver saw the loss (run.json's backend lists it)
grep -q '"executors_lost"' "$W"/cluster-all/layer-*/run.json ||
	{ echo "no run.json records the killed executor" >&2; exit 1; }
echo "standalone cluster check passed"
