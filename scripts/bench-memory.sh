#!/bin/sh
# Memory benchmark of issue 8: 4 tiles of 12288 x 12288 px, 16-bit (2x2, the report's Table 1 layout),
# estimated within -Xmx2g. Only the overlap strips are ever held as floats (the four tiles are 1.1 GiB of
# 16-bit pixels); the peak is SIFT's first octave of one 12288 x ~1430 px strip (about 11 float images,
# ~0.8 GB): -Xmx1400m passed, -Xmx1g ran out of memory. The montage is rendered once (several minutes) and kept in
# CACHE_DIR; prints the peak heap (run.json's peak_heap_mb, the sum of the heap pools' peaks) and the
# wall time. Needs target/overlap-lens.jar (mvn -B -o -q package -DskipTests).
# Usage: scripts/bench-memory.sh [CACHE_DIR (default /tmp/ol-bench)] [THREADS (default: all cores)] [XMX (default 2g)]
set -eu
cache=${1:-/tmp/ol-bench}
threads=${2:-$(nproc)}
xmx=${3:-2g}
src=$(dirname "$0")/../target/overlap-lens.jar
mkdir -p "$cache"
# a private copy: a rebuild while the benchmark runs must not swap classes under it
jar="$cache/overlap-lens.jar"
cp "$src" "$jar"
if [ ! -f "$cache/montage/project.xml" ]; then
	/usr/bin/time -f "synth 4 x 12288 px 16-bit: %e s wall, %M KB max RSS" \
		java -Xmx2g -jar "$jar" synth --out "$cache/montage" --tile 12288 --bit-depth 16 --threads "$threads"
fi
out="$cache/estimate"
rm -rf "$out"
echo "estimate -Xmx$xmx, threads=$threads, cores=$(nproc), load: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -f "estimate: %e s wall, %U s user, %M KB max RSS" \
	java "-Xmx$xmx" -jar "$jar" estimate "$cache/montage/project.xml" --out "$out" --threads "$threads"
# run.json is indented JSON: one key per line
grep -E '"(threads|total_seconds|peak_heap_mb|max_heap_mb)"' "$out/run.json" | tr -d ' ,'
