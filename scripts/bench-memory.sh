#!/usr/bin/env bash
# Memory benchmark of issue 8: estimate on 4 tiles of 12288 x 12288 px, 16-bit (the report's Table 1 layout)
# within a heap limit (default -Xmx2g). Only the overlap strips are ever held as floats (the four tiles are
# 1.1 GiB of 16-bit pixels); the peak is SIFT's first octave of one 12288 x ~1430 px strip (about 11 float
# images, ~0.8 GB): -Xmx1400m passed, -Xmx1g ran out of memory. Since issue 18 SIFT builds that octave in
# chunks of 2048 px (one strip alone: peak ~0.5 GB, runs in -Xmx512m); EXTRA="-Doverlaplens.sift.chunk=0" turns
# the chunks off for the baseline. The report-scale benchmark (scripts/bench.sh)
# does the work - the same cached montage, its 16-bit variant only - and prints the peak heap.
# Usage: scripts/bench-memory.sh [CACHE_DIR (default /tmp/overlap-lens-bench)] [XMX (default 2g)]
set -euo pipefail
VARIANTS=16bit SWEEP=false SIFT=false JAVA_OPTS="-Xmx${2:-2g} ${EXTRA:-}" exec "$(dirname "$0")/bench.sh" "${1:-/tmp/overlap-lens-bench}"
