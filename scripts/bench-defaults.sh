#!/usr/bin/env bash
# The cost of the defaults (issue 25 item 2): at the report's scale (4 x 12288^2 px tiles, Table 1 geometry),
# in -Xmx768m with 2 threads, the method's path (--model division --tile-model translation) and the defaults
# (--model auto --tile-model auto), both in the same run:
#   1. end to end: `estimate` on the synthetic 8-bit montage (rendered once into CACHE_DIR/8bit, shared with
#      scripts/bench.sh), wall and CPU seconds, the fit stage, peak heap, the model chosen, the verdict;
#   2. the fit stage alone on the same ~162k synthetic matches for both paths (fit/BenchChoice, test classpath),
#      wall and CPU seconds, peak heap and the model chosen.
# Usage: scripts/bench-defaults.sh [CACHE_DIR]   (default /tmp/overlap-lens-bench)
#   FIT=false   skip part 2;  E2E=false  skip part 1;  XMX=768m  the heap
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${1:-/tmp/overlap-lens-bench}
XMX=${XMX:-768m}
JAR=target/overlap-lens.jar
[ -f "$JAR" ] || mvn -B -o -q package -DskipTests
echo "== the defaults' cost, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), -Xmx$XMX, $(java -version 2>&1 | head -1)"
if [ "${E2E:-true}" = true ]; then
	dir="$CACHE/8bit"
	mkdir -p "$CACHE/runs"
	if [ ! -f "$dir/project.xml" ]; then
		echo "rendering 4 x 12288 px (8-bit) into $dir (minutes; once)"
		java -jar "$JAR" synth --out "$dir" --tile 12288 --bit-depth 8 --threads 2 >/dev/null
	fi
	run() { # label extra-args...
		local label=$1 out="$CACHE/runs/defaults-$1"
		shift
		rm -rf "$out"
		local t0 t1
		t0=$(date +%s.%N)
		java "-Xmx$XMX" -jar "$JAR" estimate "$dir/project.xml" --out "$out" --threads 2 "$@" >"$out.log" 2>&1 || {
			echo "$label: estimate failed, log: $out.log"
			tail -5 "$out.log"
			return
		}
		t1=$(date +%s.%N)
		python3 - "$out" "$label" "$t0" "$t1" <<'PY'
import json, sys, os
d, label, t0, t1 = sys.argv[1:]
run = json.load(open(os.path.join(d, "run.json")))
res = json.load(open(os.path.join(d, "result.json")))
st = run["stage_seconds"]
fit = sum(v for k, v in st.items() if k.startswith("fit"))
ch = (res.get("model_choice") or {}).get("chosen") or {}
what = "%s with %s tiles (chosen)" % (ch.get("model"), ch.get("tile_model")) if ch else res["model"]["type"] + " (named)"
print("%-9s end to end %6.1f s wall, %6.1f s CPU; fit stage %5.1f s; peak heap %4.0f MB of %4.0f; %s; verdict %s" % (
	label, float(t1) - float(t0), run.get("cpu_seconds", float("nan")), fit, run["peak_heap_mb"], run["max_heap_mb"],
	what, res.get("verdict", {}).get("decision")))
PY
	}
	run method --model division --tile-model translation
	run defaults
fi
if [ "${FIT:-true}" = true ]; then
	mvn -B -o -q test-compile
	cp="target/classes:target/test-classes:$(mvn -B -o -q dependency:build-classpath -Dmdep.outputFile=/dev/stdout -Dmdep.includeScope=test)"
	echo "fit stage alone, the same synthetic matches for both paths (fit/BenchChoice):"
	java "-Xmx$XMX" -cp "$cp" org.overlaplens.fit.BenchChoice fast 2
fi
