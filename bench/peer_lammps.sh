#!/usr/bin/env bash
# regoseis against LAMMPS (Debian's `lammps`, 29 Sep 2021) on the benchmark's
# HCP column (3600 grains of 2.5 cm basalt; Hertz normal, Tsuji restitution
# damping, Mindlin tangential springs on grains and walls, mu 0.5; dt 2e-6 s):
#  1. LAMMPS's contact law on single head-on contacts (grain-grain, grain-wall,
#     0.5 m/s): restitution and contact time against the analytic Hertz-Tsuji
#     figures (`regoseis collide`); stops here, loudly, when off by over 1%;
#  2. throughput on 1 and 2 cores: particle-steps per second and the ratio;
#  3. the wave on the same packing in both codes: the grains within 1.5 radii
#     of the top wall kicked down at 0.5 m/s, 5 cm slice kinetic energies every
#     5e-5 s for 0.015 s, each slice's interpolated peak time side by side;
#     fails when a slice differs by more than 2%.
# Usage: bench/peer_lammps.sh [steps]   (throughput steps, default 4000)
#   REGOSEIS_BIN   the regoseis to run (default build/release/regoseis)
#   PEER_PACKING   a LAMMPS data file to run the wave on instead of the bench's
#                  packing at rest (e.g. from `regoseis simulate --export-lammps`)
# Needs lmp, mpirun and python3 (standard library only).
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-4000}
bin=${REGOSEIS_BIN:-build/release/regoseis}
command -v lmp >/dev/null || { echo "bench/peer_lammps.sh: install LAMMPS: sudo apt-get install lammps" >&2; exit 2; }
[ -x "$bin" ] || { echo "bench/peer_lammps.sh: build regoseis first (tools/setup.sh)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
tools="python3 bench/peer/peer_tools.py"
mpi="mpirun --allow-run-as-root --oversubscribe"

# 1. The peer's contact law on single contacts. This LAMMPS build needs two
# corrections, measured here rather than trusted:
#  - damping tsuji maps the nominal restitution through Tsuji's polynomial
#    alpha(e), which is not the e a Hertz collision gets: nominal 0.5 gives
#    0.646 with limit_damping (0.616 without). regoseis's e = 0.5 (the clamped
#    Tsuji law, alpha = 0.57081) is LAMMPS's nominal 0.2964187 with
#    limit_damping (the dashpot never pulls, as in regoseis);
#  - fix wall/gran forms the wall's Hertz modulus from E/(2(1-nu)), not
#    E/(2(1-nu^2)), so E/(1+nu) = 6.24e10 is passed for the true law; and it
#    takes the Mindlin stiffness 8 G* = 7.1314e10 Pa only when given.
echo "== LAMMPS's contact law on single contacts: 2.5 cm basalt, head-on at 0.5 m/s"
"$bin" collide --speed-m-s 0.5 --restitution 0.5 1 --format json >"$out/collide.json"
dt_contact=1e-7
cor=0.2964187
law_ok=0
contact() {  # target E cor damping restitution label [--info]
  local f="$out/contact_$RANDOM.txt"
  lmp -nocite -log none -screen none -var target "$1" -var speed 0.5 -var E "$2" -var cor "$3" \
    -var damping "$4" -var dt "$dt_contact" -var steps 1600 -var out "$f" -in bench/peer/single_contact.lammps
  $tools check-contact "$f" "$dt_contact" "$out/collide.json" "$1" "$5" --label "$6" --tolerance 0.01 ${7:-} || law_ok=1
}
contact grain 7.8e10 0.0 viscoelastic 1 "grain-grain, elastic (e = 1)"
contact grain 7.8e10 "$cor" tsuji 0.5 "grain-grain, tsuji nominal $cor"
contact wall 6.24e10 0.0 viscoelastic 1 "grain-wall, elastic, E/(1+nu) passed"
contact wall 6.24e10 "$cor" tsuji 0.5 "grain-wall, tsuji nominal $cor"
echo "-- the quirks, uncorrected (not checked):"
contact grain 7.8e10 0.5 tsuji 0.5 "grain-grain, tsuji nominal 0.5" --info
contact wall 7.8e10 0.0 viscoelastic 1 "grain-wall, elastic, E passed as is" --info
if [ "$law_ok" -ne 0 ]; then
  echo "bench/peer_lammps.sh: LAMMPS's contact law is off by more than 1% on a single contact (above):" \
       "the columns would not compare like with like; stopping" >&2
  exit 1
fi

# 2. Throughput.
echo "== throughput on the reference column"
"$bin" bench --export-lammps "$out/data.lmp" --steps 10 >/dev/null
printf '%-10s %7s %14s\n' code cores particle-steps/s
declare -A rate
for cores in 1 2; do
  log="$out/lammps_$cores.log"
  $mpi -np "$cores" lmp -nocite -log "$log" -screen none \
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

# 3. The wave on one packing in both codes: regoseis runs
# bench/peer/wave_column.toml (packing.kind = "file"), LAMMPS
# bench/peer/wave_column.lammps, both from the same data file.
echo "== the wave: arrival time of each 5 cm slice's kinetic-energy peak"
packing="$out/reference_packing.data"
if [ -n "${PEER_PACKING:-}" ]; then
  cp "$PEER_PACKING" "$packing"
  echo "packing: $PEER_PACKING"
else
  # The bench's lattice at rest (its export carries the bench's own kick).
  $tools at-rest "$out/data.lmp" "$packing"
  echo "packing: the reference column's (regoseis bench --export-lammps), at rest"
fi
cp bench/peer/wave_column.toml "$out/wave_column.toml"
# One core each: the arrival times do not depend on it (both codes give the
# same result on any count), and a busy machine slows threads that wait on
# each other far more than it slows one.
OMP_NUM_THREADS=1 "$bin" simulate "$out/wave_column.toml" --threads 1 --format json >"$out/regoseis_wave.json"
read -r zbot ztop < <(awk '$3 == "zlo" && $4 == "zhi" {print $1, $2}' "$packing")
mkdir -p "$out/lammps_wave"
$mpi -np 1 lmp -nocite -log "$out/lammps_wave.log" -screen none -var data "$packing" -var out "$out/lammps_wave" \
  -var zbot "$zbot" -var ztop "$ztop" -var kick 0.5 -var depth 1.5 -var steps 7500 -in bench/peer/wave_column.lammps
$tools slices "$out/lammps_wave/slices.txt" 2e-6 >"$out/lammps_wave.json"
/usr/bin/python3 - "$out/regoseis_wave.json" "$out/lammps_wave.json" "$out/lammps_wave.log" <<'EOF'
import json, sys
r, l = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
kicked = [x for x in open(sys.argv[3]) if "atoms in group kick" in x]
print(f"kicked: {kicked[0].split()[0] if kicked else '?'} grains in LAMMPS; kick energy regoseis "
      f"{r['kick_energy_j']:.6g} J, LAMMPS (kinetic energy at the kick) {l['kinetic_energy_at_kick_j']:.6g} J")
print(f"wave speed (regoseis, slice 2): {r['wave_speed_m_s']:.5g} m/s")
EOF
$tools compare "$out/regoseis_wave.json" "$out/lammps_wave.json" --tolerance 0.02 || {
  echo "bench/peer_lammps.sh: the two codes' arrival times differ by more than 2% (above)" >&2
  exit 1
}
