#!/bin/sh
# Times the synthetic montage generator (issue 3): 4 tiles of 2048 px, and optionally one 12288 px
# 16-bit tile (pass "full"). Needs target/overlap-lens.jar (mvn -B -o -q package -DskipTests).
# Usage: scripts/bench-synth.sh [THREADS] [full]
set -eu
threads=${1:-2}
jar=$(dirname "$0")/../target/overlap-lens.jar
out=$(mktemp -d "${TMPDIR:-/tmp}/bench-synth.XXXXXX")
trap 'rm -rf "$out"' EXIT
echo "threads=$threads cores=$(nproc) load: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -f "4 x 2048 px, 8-bit: %e s wall, %U s user, %M KB max RSS" \
	java -jar "$jar" synth --out "$out/2048" --tile 2048 --threads "$threads"
if [ "${2:-}" = full ]; then
	/usr/bin/time -f "1 x 12288 px, 16-bit: %e s wall, %U s user, %M KB max RSS" \
		java -Xmx512m -jar "$jar" synth --out "$out/12288" --tile 12288 --layout 1x1 --bit-depth 16 --threads "$threads"
fi
