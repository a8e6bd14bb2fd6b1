#!/bin/sh
# Load test: a sweep of 200 tiny cases (tests/calibrate/data/load_sweep.toml)
# under `mpirun -np 2`, one rank killed with SIGKILL once some cases are stored.
# The finished cases must be kept, `--resume` must finish the sweep, and the
# result must equal an uninterrupted serial run's bit for bit (every stored
# case's observables, the fits and the laws). Prints the wall times.
#
#   mpi_kill_load_test.sh REGOSEIS COMPARE_TOOL DATA_DIR
# Exit 0: passed; 1: failed; 77: skipped (no mpirun).
set -u
bin=$1
compare=$2
data=$3
if ! command -v mpirun > /dev/null 2>&1; then
  echo "SKIPPED: mpirun is not installed (the load test needs OpenMPI's mpirun)"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/regoseis_load.XXXXXX")
trap 'rm -rf "$work"' EXIT
cp "$data/load_sweep.toml" "$data/load_hcp.toml" "$work/"
export OMP_NUM_THREADS=1
mpi="mpirun --allow-run-as-root --oversubscribe -np 2"
kill_at=60      # stored cases before rank 1 is killed
total=200

now() { date +%s.%N; }
since() { echo "$(now) $1" | awk '{printf "%.1f", $1 - $2}'; }
fail() {
  echo "FAILED: $*"
  for f in "$work"/*.err; do echo "--- $f"; tail -20 "$f"; done
  exit 1
}
stored() { ls "$work/mpi.h5.cases" 2> /dev/null | grep -c '^hcp_.*\.h5$'; }
# The pid of rank $1 of this test's job: its environment names the rank, its
# command line this test's output.
rank_pid() {
  for d in /proc/[0-9]*; do
    tr '\0' '\n' < "$d/cmdline" 2> /dev/null | grep -qx -- "$work/mpi.h5" || continue
    tr '\0' '\n' < "$d/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$1" || continue
    basename "$d"
    return
  done
}

# 1. The uninterrupted serial run.
t=$(now)
"$bin" calibrate "$work/load_sweep.toml" --out "$work/serial.h5" --no-cache --threads 1 \
  > "$work/serial.txt" 2> "$work/serial.err" || fail "the serial run failed"
serial_s=$(since "$t")

# 2. Two ranks; rank 1 killed with SIGKILL once $kill_at cases are stored.
# Periodic checkpoints every 0.5 s, so that the settle in progress on the
# killed rank may have left one for the resume to continue.
t=$(now)
$mpi "$bin" calibrate "$work/load_sweep.toml" --out "$work/mpi.h5" --no-cache --threads 1 \
  --checkpoint-interval-s 0.5 > "$work/mpi.txt" 2> "$work/mpi.err" &
job=$!
waited=0
while [ "$(stored)" -lt "$kill_at" ]; do
  kill -0 "$job" 2> /dev/null || fail "the mpirun job ended before $kill_at cases were stored"
  [ "$waited" -lt 3000 ] || fail "fewer than $kill_at cases stored after 300 s"
  sleep 0.1
  waited=$((waited + 1))
done
victim=$(rank_pid 1)
[ -n "$victim" ] || fail "rank 1 of the mpirun job not found"
kill -KILL "$victim"
at_kill=$(stored)
kill_s=$(since "$t")
wait "$job"
job_rc=$?
after_kill=$(stored)
mpi_s=$(since "$t")
checkpoints=$(ls "$work/mpi.h5.cases" | grep -c '^settling_.*\.checkpoint\.h5$')
echo "killed rank 1 (pid $victim) after ${kill_s} s with $at_kill of $total cases stored;" \
  "mpirun exited with $job_rc after ${mpi_s} s; $after_kill cases kept, $checkpoints settle checkpoint(s) left"
[ "$job_rc" -ne 0 ] || fail "mpirun reported success although a rank was killed"
[ "$after_kill" -ge "$at_kill" ] || fail "cases stored before the kill were lost ($at_kill -> $after_kill)"
[ "$after_kill" -lt "$total" ] || fail "the kill came too late: every case was finished"

# 3. Resume under mpirun: only the missing cases run.
t=$(now)
$mpi "$bin" calibrate "$work/load_sweep.toml" --out "$work/mpi.h5" --no-cache --threads 1 --resume \
  > "$work/resume.txt" 2> "$work/resume.err" || fail "the resumed run failed"
resume_s=$(since "$t")
[ "$(stored)" -eq "$total" ] || fail "$(stored) of $total cases stored after the resume"
left=$(ls "$work/mpi.h5.cases" | grep -c '^settling_')
[ "$left" -eq 0 ] || fail "$left settle checkpoint(s) left after the sweep finished"

# 4. The same results as the serial run.
"$compare" "$work/serial.h5" "$work/mpi.h5" > "$work/compare.txt" 2> "$work/compare.err" || {
  cat "$work/compare.txt"
  fail "the resumed MPI sweep differs from the serial one"
}
cat "$work/compare.txt"
echo "wall times: serial ${serial_s} s; mpirun -np 2 until rank 1 was killed ${kill_s} s" \
  "(job ended ${mpi_s} s); --resume under mpirun -np 2 ${resume_s} s ($((total - after_kill)) cases)"
echo "PASSED"
