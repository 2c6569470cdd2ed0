#!/usr/bin/env bash
# sd(K) over noise seeds / Cramer-Rao bound of the default estimator (goal <= 2). Args: [tile] [density] [seeds]
exec "$(dirname "$0")/bench-fit.sh" crb "$@"
