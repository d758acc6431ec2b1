#!/bin/bash
# DEM benchmark: the gravity packing of cases/bench/packing.toml (20,000 steps from the lattice,
# settling included) at several sizes. Prints N, steps, wall s, CPU s (user + sys of the whole
# process, start-up and output included), particle-steps per CPU second, us per particle-step,
# and the load average when it ran (the figures are noisy on a busy machine).
# usage: bench_packing.sh [DEM_EXE] [SIZES="1000 10000 50000"] [STEPS=20000] [LMP]
# With LMP (the LAMMPS executable, e.g. Debian's lmp), the same work is timed in LAMMPS too
# (tests/dem/lammps_packing.in, one process, one thread), each size right after ours.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd); SRC=$(cd "$HERE/../.." && pwd)
DEM=${1:-$SRC/build/bin/dem}; SIZES=${2:-"1000 10000 50000"}; STEPS=${3:-20000}; LMP=${4:-}
WORK=$(mktemp -d /tmp/dem_bench.XXXXXX); trap 'rm -rf "$WORK"' EXIT
END=$(/usr/bin/python3 -c "print($STEPS * 2e-5)")
printf "%-7s %8s %7s %8s %8s %18s %16s %13s  %s\n" code N steps wall_s cpu_s particle-steps/cpu-s us/particle-step \
  state-checks load
report() {  # code N wall user sys load [state-check seconds]
  /usr/bin/python3 -c "
n, steps, wall, cpu, checks = $2, $STEPS, $3, $4 + $5, '${7:-}'
share = f'{100 * float(checks) / wall:.3f} %' if checks else '-'
print(f'{\"$1\":<7} {n:8d} {steps:7d} {wall:8.2f} {cpu:8.2f} {n * steps / cpu:18.3e} {1e6 * cpu / (n * steps):16.4f} {share:>13}  $6')"
}
for N in $SIZES; do
  CSV=$WORK/box$N.csv
  /usr/bin/python3 "$SRC/tools/dem_gen_box.py" "$N" "$CSV" > /dev/null
  W=$(sed -n 's/^# box 0<x<\([0-9.]*\),.*/\1/p' "$CSV")
  LOAD=$(cut -d' ' -f1-3 /proc/loadavg)
  /usr/bin/time -f "%e %U %S" -o "$WORK/time" "$DEM" run "$SRC/cases/bench/packing.toml" \
      --out "$WORK/dem$N.h5" --set run.end_time="$END" --set dem.particles.file="$CSV" \
      --set "dem.wall[0].points=[-1.0, 0.0, $W, 0.0]" --set "dem.wall[2].points=[$W, -1.0, $W, 10.0]" \
      2> "$WORK/dem$N.log"  # (the run's log: the overlap warning of the transient impacts, phase times)
  read -r WALL USR SYS < "$WORK/time"
  CHECKS=$(sed -n 's/.*state checks \([0-9.e+-]*\) s.*/\1/p' "$WORK/dem$N.log")
  report dem "$N" "$WALL" "$USR" "$SYS" "$LOAD" "$CHECKS"
  [ -z "$LMP" ] && continue
  # the same discs as a LAMMPS data file (atom_style sphere: id type diameter density x y z)
  /usr/bin/python3 "$SRC/tools/dem_lammps_data.py" "$CSV" "$WORK/box$N.data" "$W"
  LOAD=$(cut -d' ' -f1-3 /proc/loadavg)
  (cd "$WORK" && /usr/bin/time -f "%e %U %S" -o "$WORK/time" "$LMP" -in "$HERE/lammps_packing.in" \
      -var data "box$N.data" -var width "$W" -var steps "$STEPS" -log none -screen none)
  read -r WALL USR SYS < "$WORK/time"
  report lammps "$N" "$WALL" "$USR" "$SYS" "$LOAD"
done
