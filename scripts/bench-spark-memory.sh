#!/usr/bin/env bash
# Executor memory per core, measured on a standalone cluster (issue 18): the report-scale montage of
# scripts/bench-memory.sh (4 tiles of 12288 x 12288 px, 16-bit; its cache) estimated by the Spark job on a
# Master and 2 Workers x 1 core started from the jar (scripts/spark-cluster.sh), once per executor memory
# given. Each executor logs its GC (-Xlog:gc, through spark.executor.extraJavaOptions); the script prints
# whether the job passed, its wall time (cluster start-up included), and per executor the heap in use before
# a pause (at most its -Xmx: G1 collects when the heap is full), the most still live after one (the data
# the executor had to hold) and the number of full collections.
# Usage: scripts/bench-spark-memory.sh [CACHE_DIR (/tmp/overlap-lens-bench)] [EXECUTOR_MEMORY... (768m 512m)]
#   after: mvn -B install -DskipTests; cd spark && mvn -B package; the cache: scripts/bench-memory.sh CACHE_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${1:-/tmp/overlap-lens-bench}
shift || true
MEMORIES=("$@")
[ ${#MEMORIES[@]} -gt 0 ] || MEMORIES=(768m 512m)
SPARK_JAR=spark/target/overlap-lens-spark.jar
P=$CACHE/16bit/project.xml
[ -e "$SPARK_JAR" ] || { echo "missing $SPARK_JAR: build first (mvn -B install -DskipTests; cd spark && mvn -B package)" >&2; exit 2; }
[ -e "$P" ] || { echo "no $P: scripts/bench-memory.sh $CACHE renders it (4 x 12288^2 16-bit, a few minutes)" >&2; exit 2; }
. scripts/spark-cluster.sh
W=$(mktemp -d "${TMPDIR:-/tmp}/overlaplens-bench-spark-memory.XXXXXX")
trap 'stop_spark_cluster; echo "work folder: $W"' EXIT
echo "== $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg); $P on 2 workers x 1 core"
for mem in "${MEMORIES[@]}"; do
	d=$W/$mem
	mkdir -p "$d"
	start_spark_cluster "$d" 2 1 1g >/dev/null
	t0=$(date +%s.%N)
	status=passed
	java -Xmx2g -Dspark.executor.memory="$mem" -Dspark.executor.extraJavaOptions="-Xlog:gc:file=$d/gc-%p.log" \
		-jar "$SPARK_JAR" --master "$SPARK_MASTER_URL" estimate "$P" --out "$d/out" >"$d/job.log" 2>&1 || status=FAILED
	secs=$(echo "$(date +%s.%N) - $t0" | bc)
	stop_spark_cluster
	printf "== executor memory %s: %s in %.0f s (load %s)%s\n" "$mem" "$status" "$secs" "$(cut -d' ' -f1-3 /proc/loadavg)" \
		"$([ $status = passed ] || echo ": $(tail -1 "$d/job.log")")"
	for g in "$d"/gc-*.log; do
		[ -e "$g" ] || continue
		# "GC(3) Pause Young (Normal) (G1 Evacuation Pause) 412M->105M(768M) 9.8ms": 412M in use before the
		# pause (garbage included: it runs when the heap is full), 105M still live after it
		python3 - "$g" <<'PY'
import re, sys
before, after, size = [], [], []
for line in open(sys.argv[1]):
	m = re.search(r"Pause (Young|Full).*?(\d+)M->(\d+)M\((\d+)M\)", line)
	if m: before.append(int(m.group(2))); after.append(int(m.group(3))); size.append(int(m.group(4)))
full = sum(1 for line in open(sys.argv[1]) if "Pause Full" in line)
print("   executor JVM %s: %d pauses (%d full), heap in use before a pause up to %s MB, live after one up to %s MB, "
	"heap size up to %s MB" % (sys.argv[1].split("gc-")[-1][:-4], len(before), full, max(before, default="?"),
	max(after, default="?"), max(size, default="?")))
PY
	done
	grep -l "OutOfMemoryError" "$d"/worker-*/app-*/*/stderr 2>/dev/null | sed 's/^/   out of memory: /' || true
done
