#!/usr/bin/env bash
# Many-tile benchmark (issue 32): synthetic layers of 2x2, 10x10, 20x20 and 40x40 tiles (384 px, 15% overlap),
# estimate end to end in a JVM with -Xmx2g, with --model auto --tile-model auto and with --model division
# --tile-model translation, on the same layer in the same run. Prints per run the wall seconds, the fit stage's
# seconds, the peak heap (run.json) and the peak RSS, the machine's load before and after, and the fitted cost
# exponent of the fit stage (least squares of log seconds on log tiles over the layers of 100 tiles or more).
#
# Usage: scripts/bench-tiles.sh [CACHE_DIR]   (default /tmp/overlap-lens-tiles)
#   LAYOUTS="2x2 10x10 20x20 40x40"   the layers (synth --layout), rendered once into CACHE_DIR/<layout>
#   XMX=2g                              the heap limit of every run
#   OPTIONS="auto/auto division/translation"   model/tile-model pairs to run
#   BASE_JAR=path/to/older/overlap-lens.jar    also run division/translation with that build (the baseline)
#   TIMEOUT=1200                        seconds after which a run is stopped (reported as such)
# Runs with nice -n 10 (the machine is shared); compare only numbers from one run of this script.
set -euo pipefail
cd "$(dirname "$0")/.."
CACHE=${1:-/tmp/overlap-lens-tiles}
LAYOUTS=${LAYOUTS:-"2x2 10x10 20x20 40x40"}
OPTIONS=${OPTIONS:-"auto/auto division/translation"}
XMX=${XMX:-2g}
TIMEOUT=${TIMEOUT:-1200}
JAR=target/overlap-lens.jar
[ -f "$JAR" ] || mvn -B -o -q package -DskipTests
mkdir -p "$CACHE/runs"
load() { cut -d' ' -f1-3 /proc/loadavg; }
echo "== OverlapLens many-tile benchmark, $(nproc) cores, load $(load), -Xmx$XMX, $(java -version 2>&1 | head -1)"
RESULTS="$CACHE/runs/results.tsv"
: >"$RESULTS"

run() { # label jar layout model tilemodel
	local label=$1 jar=$2 layout=$3 model=$4 tm=$5
	local out="$CACHE/runs/$layout-$label-$model-$tm"
	rm -rf "$out"
	local before after rc=0
	before=$(load)
	/usr/bin/time -f "%e %M" -o "$out.time" timeout "$TIMEOUT" nice -n 10 java -Xmx"$XMX" -jar "$jar" estimate \
		"$CACHE/$layout/project.xml" --out "$out" --model "$model" --tile-model "$tm" >"$out.log" 2>&1 || rc=$?
	after=$(load)
	python3 - "$out" "$label" "$layout" "$model/$tm" "$rc" "$before" "$after" >>"$RESULTS" <<'EOF'
import json, os, sys
out, label, layout, opts, rc, before, after = sys.argv[1:]
c, r = (int(v) for v in layout.split("x"))
wall, rss = open(out + ".time").read().split()[-2:] if os.path.exists(out + ".time") else ("nan", "0")
fit = heap = float("nan")
choice = "-"
if os.path.exists(os.path.join(out, "run.json")):
	run = json.load(open(os.path.join(out, "run.json")))
	fit = run["stage_seconds"].get("fit", float("nan"))
	heap = run.get("peak_heap_mb", float("nan"))
if os.path.exists(os.path.join(out, "result.json")):
	res = json.load(open(os.path.join(out, "result.json")))
	mc = res.get("model_choice")
	if mc:
		ch = mc["chosen"]
		choice = ch["model"] + (" d=%d" % ch["degree"] if "degree" in ch else "") + "/" + ch["tile_model"]
		choice += " on " + (mc["tiles"]["chosen_on"] + " (%d of %d)" % (mc["tiles"]["tiles"], mc["tiles"]["of"])
			if "tiles" in mc else "all tiles")
status = "ok" if rc == "0" else ("timeout" if rc in ("124", "137") else "rc=" + rc)
print("\t".join([layout, str(c * r), label, opts, status, wall, "%.2f" % fit, "%.0f" % heap, "%.0f" % (int(rss) / 1024),
	before, after, choice]))
EOF
	tail -1 "$RESULTS" | awk -F'\t' '{printf "%-6s %5s tiles  %-5s %-22s %-7s wall %7s s  fit %7s s  heap %5s MB  rss %5s MB  load %s -> %s  %s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12}'
}

for layout in $LAYOUTS; do
	if [ ! -f "$CACHE/$layout/project.xml" ]; then
		nice -n 10 java -Xmx"$XMX" -jar "$JAR" synth --layout "$layout" --tile 384 --overlap 0.15 --out "$CACHE/$layout" \
			>/dev/null
	fi
	for o in $OPTIONS; do run new "$JAR" "$layout" "${o%/*}" "${o#*/}"; done
	if [ -n "${BASE_JAR:-}" ]; then run base "$BASE_JAR" "$layout" division translation; fi
done

python3 - "$RESULTS" <<'EOF'
import math, sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1]) if l.strip()]
print("== fit-stage cost exponent (seconds ~ tiles^a, layers of 100 tiles or more, finished runs)")
for key in sorted({(r[2], r[3]) for r in rows}):
	pts = [(math.log(int(r[1])), math.log(float(r[6]))) for r in rows if (r[2], r[3]) == key and r[4] == "ok" and
		int(r[1]) >= 100 and float(r[6]) > 0]
	if len(pts) < 2:
		print("  %s %s: too few layers" % key)
		continue
	mx = sum(p[0] for p in pts) / len(pts)
	my = sum(p[1] for p in pts) / len(pts)
	a = sum((p[0] - mx) * (p[1] - my) for p in pts) / sum((p[0] - mx) ** 2 for p in pts)
	print("  %s %s: a = %.2f over %d layers" % (key[0], key[1], a, len(pts)))
by = {(r[0], r[2], r[3]): r for r in rows}
print("== auto/auto against division/translation on the same layer (wall seconds)")
for layout in dict.fromkeys(r[0] for r in rows):
	aa, dt = by.get((layout, "new", "auto/auto")), by.get((layout, "new", "division/translation"))
	if aa and dt and aa[4] == "ok" and dt[4] == "ok":
		print("  %s: %.2f x" % (layout, float(aa[5]) / float(dt[5])))
EOF
