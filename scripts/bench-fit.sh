#!/usr/bin/env bash
# Benchmarks of the estimators (not unit tests): Cramer-Rao efficiency and the offset sweep.
#   scripts/bench-fit.sh crb [tile width] [matches per Mpx^2] [seeds]
#   scripts/bench-fit.sh sweep [out dir] [matches per Mpx^2]
#   scripts/bench-fit.sh pooled [layers=1] [matches per Mpx^2=2500] [threads=2] [folds=5]
#     driver heap and time of one pooled fit over report-scale layers (issue 18), in a JVM with
#     JAVA_OPTS (default -Xmx2g); e.g. for L in 1 5 20; do scripts/bench-fit.sh pooled $L; done
set -euo pipefail
cd "$(dirname "$0")/.."
mvn -B -o -q test-compile
cp="target/classes:target/test-classes:$(mvn -B -o -q dependency:build-classpath -Dmdep.outputFile=/dev/stdout -Dmdep.includeScope=test)"
what="${1:-crb}"
shift || true
case "$what" in
	crb) exec java -cp "$cp" org.overlaplens.fit.BenchCrb "$@" ;;
	sweep) exec java -cp "$cp" org.overlaplens.fit.BenchSweep "$@" ;;
	pooled) exec java ${JAVA_OPTS:--Xmx2g} -cp "$cp" org.overlaplens.fit.BenchPooledFit "$@" ;;
	*) echo "usage: $0 crb|sweep|pooled [args]" >&2; exit 2 ;;
esac
