#!/usr/bin/env bash
# Report-scale benchmark (issue 9): four 12288 x 12288 tiles (Table 1 geometry), 8- and 16-bit, estimate end
# to end in a JVM with -Xmx2g and 2 threads, then the report's 105-cell offset sweep as a separate run, then
# (in the same run, as the baseline on this noisy machine) our SIFT and BoofCV's on one 1200 x 12288 strip
# (scripts/bench-sift.sh). Prints per-stage wall seconds and peak heap (run.json), features per tile and
# matches per overlap (result.json "input").
#
# Usage: scripts/bench.sh [CACHE_DIR]   (default /tmp/overlap-lens-bench)
#   The montages are rendered once into CACHE_DIR/8bit and CACHE_DIR/16bit (skipped when project.xml is
#   there; scripts/bench-memory.sh shares them). Rendering takes minutes per tile on 2 cores: the first
#   run is dominated by it. Outputs go to CACHE_DIR/runs/.
#   VARIANTS="8bit"   only the 8-bit montage (default "8bit 16bit")
#   SWEEP=false       skip the sweep run;  SIFT=false  skip the SIFT/BoofCV baseline
#   JAVA_OPTS="..."   extra JVM options for estimate (e.g. JFR: -XX:StartFlightRecording=filename=x.jfr)
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${1:-/tmp/overlap-lens-bench}
VARIANTS=${VARIANTS:-"8bit 16bit"}
JAR=target/overlap-lens.jar
[ -f "$JAR" ] || mvn -B -o -q package -DskipTests
mkdir -p "$CACHE/runs"
echo "== OverlapLens report-scale benchmark, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(java -version 2>&1 | head -1)"

render() { # variant bits
	local dir="$CACHE/$1"
	if [ -f "$dir/project.xml" ]; then
		echo "montage $1: cached in $dir"
		return
	fi
	# one renderer per variant even when bench-memory.sh runs at the same time
	(
		flock 9
		if [ ! -f "$dir/project.xml" ]; then
			echo "montage $1: rendering 4 x 12288 px ($2-bit) into $dir (minutes; once)"
			local t0=$SECONDS
			java -jar "$JAR" synth --out "$dir" --tile 12288 --bit-depth "$2" --threads 2 >/dev/null
			echo "montage $1: rendered in $((SECONDS - t0)) s"
		fi
	) 9>"$CACHE/$1.lock"
}

summary() { # output folder
	python3 - "$1" <<'EOF'
import json, sys, os
d = sys.argv[1]
run = json.load(open(os.path.join(d, "run.json")))
res = json.load(open(os.path.join(d, "result.json")))
st = run["stage_seconds"]
cpu = run.get("stage_cpu_seconds", {})
feats = {t["oid"]: t["features"] for t in res["input"]["tiles"]}
print("  stage              wall s    cpu s   detail")
for k, v in st.items():
	extra = ""
	if k.startswith("features "):
		extra = "%d features" % feats.get(k.split(" ", 1)[1], -1)
	print("  %-18s %7.2f  %7.2f   %s" % (k, v, cpu.get(k, float("nan")), extra))
for k, v in run.get("background_seconds", {}).items():
	print("  %-18s %7.2f            on a background thread during the features" % (k, v))
for p in res["input"]["pairs"]:
	print("  pair %-13s %7s            %d matches (%s)" % (p["pair"], "", p["matches"], p["kind"]))
npairs = max(1, len(res["input"]["pairs"]))
if "matching" in st:
	print("  matching per pair  %7.3f" % (st["matching"] / npairs))
print("  total              %7.2f  %7.2f   %d threads" % (run["total_seconds"], run.get("cpu_seconds", float("nan")),
	run["threads"]))
print("  heap: peak %.0f MB (sum of the heap pools' peaks: an upper bound) of -Xmx %.0f MB" % (run["peak_heap_mb"],
	run["max_heap_mb"]))
EOF
}

estimate() { # label project out extra-args...
	local label=$1 project=$2 out=$3
	shift 3
	rm -rf "$out"
	local t0
	t0=$(date +%s.%N)
	# shellcheck disable=SC2086
	java -Xmx2g ${JAVA_OPTS:-} -jar "$JAR" estimate "$project" --out "$out" --threads 2 "$@" >"$out.log" 2>&1 || {
		echo "estimate failed ($label), log: $out.log"
		tail -5 "$out.log"
		return 1
	}
	printf "== %s: %.1f s wall for the whole JVM (estimate%s), load %s\n" "$label" "$(echo "$(date +%s.%N) - $t0" | bc)" \
		"${*:+ $*}" "$(cut -d' ' -f1-3 /proc/loadavg)"
	summary "$out"
}

for v in $VARIANTS; do
	case $v in
		8bit) render 8bit 8 ;;
		16bit) render 16bit 16 ;;
		*) echo "unknown variant $v (8bit, 16bit)"; exit 2 ;;
	esac
done
for v in $VARIANTS; do
	estimate "estimate $v" "$CACHE/$v/project.xml" "$CACHE/runs/$v"
done
if [ "${SWEEP:-true}" = true ]; then
	v=${VARIANTS%% *}
	estimate "sweep $v" "$CACHE/$v/project.xml" "$CACHE/runs/$v-sweep" --tiles 0,1 --objective paper \
		--regularizer r2 --sweep-dx -50:50:5 --sweep-dy -10:10:5
fi
if [ "${SIFT:-true}" = true ]; then
	scripts/bench-sift.sh 1200 12288
fi
