#!/usr/bin/env bash
# Throughput of regoseis against LAMMPS (Debian's `lammps`) on the same
# reference column, on 1 and 2 cores: particle-steps per second and the ratio.
# Usage: bench/peer_lammps.sh [steps]   (needs build/release/regoseis and lmp)
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-4000}
bin=build/release/regoseis
command -v lmp >/dev/null || { echo "bench/peer_lammps.sh: install LAMMPS: sudo apt-get install lammps" >&2; exit 2; }
[ -x "$bin" ] || { echo "bench/peer_lammps.sh: build regoseis first (tools/setup.sh)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" bench --export-lammps "$out/data.lmp" --steps 10 >/dev/null

printf '%-10s %7s %14s\n' code cores particle-steps/s
declare -A rate
for cores in 1 2; do
  log="$out/lammps_$cores.log"
  mpirun --allow-run-as-root --oversubscribe -np "$cores" lmp -nocite -log "$log" -screen none \
    -var data "$out/data.lmp" -var out "$out" -var steps "$steps" -in bench/peer/reference_column.lammps
  # "Loop time of T on P procs for N steps with A atoms" (the last run is the timed one).
  read -r t n a < <(grep "^Loop time" "$log" | tail -1 | awk '{print $4, $9, $12}')
  rate[lammps_$cores]=$(awk -v t="$t" -v n="$n" -v a="$a" 'BEGIN{printf "%.4g", n*a/t}')
  printf '%-10s %7d %14s\n' lammps "$cores" "${rate[lammps_$cores]}"
  r=$(OMP_NUM_THREADS=$cores "$bin" bench --threads "$cores" --steps "$steps" --format json |
      /usr/bin/python3 -c 'import json,sys; print("%.4g" % json.load(sys.stdin)["particle_steps_per_s"])')
  rate[regoseis_$cores]=$r
  printf '%-10s %7d %14s\n' regoseis "$cores" "$r"
done
for cores in 1 2; do
  awk -v a="${rate[regoseis_$cores]}" -v b="${rate[lammps_$cores]}" -v c="$cores" \
    'BEGIN{printf "ratio regoseis/lammps on %d core(s): %.2f\n", c, a/b}'
done
