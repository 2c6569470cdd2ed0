#!/usr/bin/env bash
# Benchmarks of the estimators (not unit tests): Cramer-Rao efficiency and the offset sweep.
#   scripts/bench-fit.sh crb [tile width] [matches per Mpx^2] [seeds]
#   scripts/bench-fit.sh sweep [out dir] [matches per Mpx^2]
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -B -o -q test-compile
cp="target/classes:target/test-classes:$(mvn -B -o -q dependency:build-classpath -Dmdep.outputFile=/dev/stdout -Dmdep.includeScope=test)"
what="${1:-crb}"
shift || true
case "$what" in
	crb) exec java -cp "$cp" org.overlaplens.fit.BenchCrb "$@" ;;
	sweep) exec java -cp "$cp" org.overlaplens.fit.BenchSweep "$@" ;;
	*) echo "usage: $0 crb|sweep [args]" >&2; exit 2 ;;
esac
