#!/bin/bash
# DEM benchmark: cost of a superquadric contact against a disc contact. The gravity packing of
# cases/bench/packing.toml (N particles from the same lattice, 20,000 steps, settling included),
# once with the discs of tools/dem_gen_box.py and once per exponent with superquadrics at the
# same places: a = 0.49 d, b = 0.7 a, random angles (seed 1). n = 2 and 4 take the integer-power
# fast path, n = 3.3 std::pow. Prints the contact phase's wall seconds, closed contacts x steps,
# microseconds per closed contact (the contact phase over it: broad phase excluded, the pairs
# that are candidates but do not touch included), its ratio to the discs', the Newton
# iterations per contact-point search, the whole process's CPU seconds (user + sys) over
# particle-steps, and the load average. With LMP (the LAMMPS executable, e.g. Debian's lmp) the
# same discs run in LAMMPS too (tests/dem/lammps_packing.in, one process, one thread, the same
# law), right after ours: its row has only the whole-process figure, and the last column of
# every row is that figure over LAMMPS's (a stone of ours against a disc of a widely used code).
# usage: bench_superquadric.sh [DEM_EXE] [N=2000] [STEPS=20000] [EXPONENTS="2 4 3.3"] [LMP]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd); SRC=$(cd "$HERE/../.." && pwd)
DEM=${1:-$SRC/build/bin/dem}; N=${2:-2000}; STEPS=${3:-20000}; EXPONENTS=${4:-"2 4 3.3"}; LMP=${5:-}
WORK=$(mktemp -d /tmp/dem_bench_sq.XXXXXX); trap 'rm -rf "$WORK"' EXIT
END=$(/usr/bin/python3 -c "print($STEPS * 2e-5)")
/usr/bin/python3 "$SRC/tools/dem_gen_box.py" "$N" "$WORK/discs.csv" > /dev/null
W=$(sed -n 's/^# box 0<x<\([0-9.]*\),.*/\1/p' "$WORK/discs.csv")
for n in $EXPONENTS; do
  /usr/bin/python3 - "$WORK/discs.csv" "$WORK/sq$n.csv" "$n" <<'PY'
import random, sys
rng = random.Random(1)
lines = open(sys.argv[1]).read().splitlines()
with open(sys.argv[2], 'w') as f:
    f.write(lines[0] + '\nid,x,y,theta,a,b,n\n')
    for l in lines:
        if l[:1].isdigit():
            i, x, y, d = l.split(',')
            a = 0.49 * float(d)
            f.write(f'{i},{x},{y},{rng.uniform(0, 6.283185307):.6f},{a:.6f},{0.7 * a:.6f},{sys.argv[3]}\n')
PY
done
LMP_US=
if [ -n "$LMP" ]; then  # the same discs as a LAMMPS data file
  /usr/bin/python3 "$SRC/tools/dem_lammps_data.py" "$WORK/discs.csv" "$WORK/box.data" "$W"
fi
lammps_us() {  # LAMMPS on the discs: whole-process CPU us per particle-step
  (cd "$WORK" && /usr/bin/time -f "%U %S" -o "$WORK/time_lmp" "$LMP" -in "$HERE/lammps_packing.in" \
      -var data box.data -var width "$W" -var steps "$STEPS" -log none -screen none)
  read -r U S < "$WORK/time_lmp"
  /usr/bin/python3 -c "print(1e6 * ($U + $S) / ($N * $STEPS))"
}
printf "%-10s %7s %7s %10s %16s %14s %9s %11s %12s %8s  %s\n" shape N steps contact_s contacts*steps us/contact x_disc \
  newton/srch us/prt-step x_lammps load
DISC_US=
for shape in disc $EXPONENTS; do
  CSV=$WORK/discs.csv; [ "$shape" != disc ] && CSV=$WORK/sq$shape.csv
  LOAD=$(cut -d' ' -f1-3 /proc/loadavg)
  /usr/bin/time -f "%U %S" -o "$WORK/time" "$DEM" run "$SRC/cases/bench/packing.toml" --out "$WORK/out.h5" --set run.end_time="$END" \
      --set dem.particles.file="$CSV" --set "dem.wall[0].points=[-1.0, 0.0, $W, 0.0]" \
      --set "dem.wall[2].points=[$W, -1.0, $W, 10.0]" 2> "$WORK/log"
  SEC=$(sed -n 's/.*contact forces \([0-9.e+-]*\) s,.*/\1/p' "$WORK/log")
  CS=$(sed -n 's/.*closed contacts x steps \([0-9]*\),.*/\1/p' "$WORK/log")
  US=$(sed -n 's/.*contact forces \([0-9.e+-]*\) us per closed contact.*/\1/p' "$WORK/log")
  IT=$(sed -n 's/.*searches [0-9]*: \([0-9.e+-]*\) Newton.*/\1/p' "$WORK/log"); IT=${IT:--}
  read -r U S < "$WORK/time"
  PS=$(/usr/bin/python3 -c "print(1e6 * ($U + $S) / ($N * $STEPS))")
  [ "$shape" = disc ] && DISC_US=$US
  if [ "$shape" = disc ] && [ -n "$LMP" ]; then LMP_US=$(lammps_us); fi
  XL=-; [ -n "$LMP_US" ] && XL=$(/usr/bin/python3 -c "print(f'{$PS / $LMP_US:.2f}')")
  NAME=$shape; [ "$shape" != disc ] && NAME="sq n=$shape"
  /usr/bin/python3 -c "print(f'{\"$NAME\":<10} {$N:7d} {$STEPS:7d} {$SEC:10.3f} {$CS:16d} {$US:14.4f} {$US / $DISC_US:9.1f} {\"$IT\":>11} {$PS:12.4f} {\"$XL\":>8}  $LOAD')"
done
if [ -n "$LMP_US" ]; then
  /usr/bin/python3 -c "print(f'{\"lammps\":<10} {$N:7d} {$STEPS:7d} {\"-\":>10} {\"-\":>16} {\"-\":>14} {\"-\":>9} {\"-\":>11} {$LMP_US:12.4f} {1:8.2f}')"
fi
