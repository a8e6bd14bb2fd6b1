#!/bin/sh
# The pair loop runs in vector lanes only when every law it calls is inlined
# into it: a call left in the loop runs the law one pair at a time, at nearly
# twice the cost of a step, with the same numbers, so no physics test can see
# it (docs/performance.md). This reads the optimised build's code: each of the
# twelve kernels' pair loops may call OpenMP's thread queries (the orphaned
# loop's static split) and the block's loads (gather_pair_geometry,
# once a block of pairs, dem_core/pair_geometry.hpp), and nothing else.
# Usage: pair_loop_inlined_test.sh <object or library with the kernels>
set -eu
lib=$1
command -v objdump >/dev/null || { echo "objdump (binutils) not found: skipped"; exit 77; }
objdump -d --no-show-raw-insn -C "$lib" | awk '
  /^[0-9a-f]+ <.*>:$/ { fn = $0; inloop = (fn ~ /detail::pair_loop</); if (inloop) loops++; next }
  inloop && /call/ && $0 !~ /<omp_get_(thread_num|num_threads)@plt>/ &&
    $0 !~ /<regoseis::dem::gather_pair_geometry\(/ {
    callee = match($0, /<.*>/) ? substr($0, RSTART + 1, 120) : $0
    print "a call in a pair loop: " callee "... in " substr(fn, 1, 200); bad++
  }
  END {
    if (loops != 12) { print "expected the twelve kernels pair loops, found " loops + 0; exit 1 }
    if (bad) exit 1
    print "the twelve kernels pair loops call no law: only OpenMP and the block loads"
  }'
