#!/usr/bin/env bash
# Accuracy of estimate over many seeds, on montages of two independent renderers (issue 13): the test
# renderer (org.overlaplens.testmontage, real EM texture from ../shared when present) and synth. Prints
# per case and renderer the rms over seeds of (K error / its standard error) and of (centre error / its
# standard error), the largest |K error| / K, and any failed runs.
#   scripts/bench-accuracy.sh [seeds=20] [tile=1024] [cases=all|default,k-zero,...] [renderers=both|testmontage|synth] [jobs=cores]
# Set CP to a ready classpath to skip Maven's dependency plugin (e.g. offline without it).
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -B -o -q test-compile
if [ -z "${CP:-}" ]; then
	CP="target/classes:target/test-classes:$(mvn -B -q dependency:build-classpath -Dmdep.outputFile=/dev/stdout -Dmdep.includeScope=test)"
fi
exec java -Xmx3g -Djava.awt.headless=true -cp "$CP" org.overlaplens.testmontage.BenchAccuracy "$@"
