#!/usr/bin/env bash
# Whole-tile benchmark (issue 15 item 1): synth renders montages through real TEMCA lens calibrations
# (../shared/data/render-lens-calibrations, each field's best-fit affine removed) in the report's 2x2 (10%
# overlap), 3x3 with 20% and 3x3 with 50% overlap; estimate with its defaults fits each (BENCH_ARGS: other
# options, e.g. BENCH_ARGS="--model division --tile-model translation", the method's own path); the written correction
# is judged against the true field over the whole tile (41x41 grid, modulo the least-squares affine).
# Prints one line per montage and, per geometry, the median and max over calibrations of the field error
# with and without the correction, how often the correction was worse, and how often the verdict said "apply" to a
# correction worse than none. Skips when ../shared is absent.
#   scripts/bench-fields.sh [calibrations=3|all] [tile=1280x1080] [geometries=all|2x2-10,3x3-20,3x3-50] [jobs=cores] [file]
# calibrations counts distinct fields (15 in ../shared). Defaults (3 fields x 3 geometries, 1280x1080) take about 6 min on 2 cores;
# all 15 about an hour (2 jobs on 2 shared cores).
# RENDERER=testmontage renders with the tests' independent MontageRenderer instead of synth (same fields).
# Set CP to a ready classpath to skip Maven's dependency plugin.
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -B -o -q test-compile
if [ -z "${CP:-}" ]; then
	CP="target/classes:target/test-classes:$(mvn -B -o -q dependency:build-classpath -Dmdep.outputFile=/dev/stdout -Dmdep.includeScope=test)"
fi
# scripts/bench-fields.sh prior [calibrations=3] [tile=640x540] [geometries=2x2-10,3x3-20] [file]: estimate --prior
# (issue 30): the same field, a 5% stronger one and another camera's as the prior (testmontage/BenchPrior);
# BENCH_PRIORS=none,same,drift5,drift25,other picks the priors
MAIN=org.overlaplens.testmontage.BenchFields
if [ "${1:-}" = prior ]; then MAIN=org.overlaplens.testmontage.BenchPrior; shift; fi
exec java -Xmx3g -Djava.awt.headless=true -Dbench.renderer="${RENDERER:-synth}" -Dbench.args="${BENCH_ARGS:-}" -Dbench.priors="${BENCH_PRIORS:-none,same,drift5,other}" -cp "$CP" "$MAIN" "$@"
