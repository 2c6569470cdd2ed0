#!/bin/sh
# Benchmark of the window matcher on one report-sized overlap strip pair (1200 x 12288 px, ~100k
# features per tile) and of the translation estimate. Usage: scripts/bench-match.sh [features] [threads]
set -e
cd "$(dirname "$0")/.."
mvn -B -o -q test-compile
java -Xmx2g -cp target/classes:target/test-classes org.overlaplens.match.MatchBenchmark "$@"
