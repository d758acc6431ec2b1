#!/bin/sh
# The wave makers' active absorption measured directly: a hump of water (0.02 m high, 0.3 m wide,
# at x = 6 m) released from rest in the peers' tank (cases/verification/regular_waves.toml with
# the radiating side in place of its damping zone) sends a broadband packet each way. The
# right-going one leaves through the radiating side (Kr 0.3-1.3 % over kh 0.5-2, test
# flume_radiating_kh); the left-going one passes the gauges 3.01, 3.27, 3.71 m, reaches the wave
# maker, whose target is still water (H 1e-6 m), and what it reflects passes the gauges again
# right-going. Bin by bin over 0-40 s (waves_analysis.transient_split), the right-going energy over
# the left-going one within 0.04 Hz of each kh is the wave maker's reflection there.
# Checks (a wave maker of either kind, `generating` and `piston`, broadband absorber): the
# generating side below 5 % at kh 0.5, 0.96, 1.5, 2.0 (measured 3.2 / 4.5 / 4.3 / 3.4 %: it
# answers the surface extrapolated to the step's end, flume/boundary.hpp SurfaceAhead, through the
# broadband filter's boosted fit; that filter's linear theory with the gauge at the paddle
# 3.0 / 4.1 / - / 4.1 % at kh 0.5 / 1 / 2, flume/waves/absorption.hpp); the piston below 9 %
# (measured 4.6 / 8.0 / 7.5 / 3.3 %: it answers the surface read at the step's start, a step behind
# the velocity it sets, through the gain-1 fit, since with the lead or the boosted fit the air above
# its kh 3 waves ran away); and, the method's own check, without absorption the generating side
# reflects like a wall: within 5 % of 100 % (97-101 %).
# usage: test_paddle_reflection.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
/usr/bin/python3 "$src/tests/flume/radiating_tank.py" "$src/cases/verification/regular_waves.toml" "$work/tank.toml"
run() {  # run NAME LEFT ABSORPTION
  extra=""
  [ "$2" = piston ] && extra="--set flume.wave.stroke=1e-6"
  "$bin/flume" run "$work/tank.toml" --out "$work/$1.h5" --quiet --set flume.boundary.left="$2" \
      --set flume.wave.theory=airy --set flume.wave.height=1e-6 $extra --set flume.wave.period=1.5 \
      --set flume.wave.ramp_periods=0 --set flume.wave.absorption="$3" --set run.end_time=40 \
      --set 'flume.initial_box=[{x0 = 6.0, x1 = 6.3, y0 = 0.0, y1 = 0.42}]'
}
run generating generating broadband
run piston piston broadband
run none generating none
/usr/bin/python3 - "$work" "$src/tools" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
import h5py
import paddle_reflection
ok = True
for name, lo, hi in (('generating', 0.0, 0.05), ('piston', 0.0, 0.09), ('none', 0.95, 1.05)):
    f = h5py.File(f'{sys.argv[1]}/{name}.h5', 'r')
    t, eta, x = f['/probes/time'][:], f['/probes/eta'][:], f['/probes/x'][:]
    reflection = paddle_reflection.reflection_of(t, eta[:, 1:4], x[1:4], 0.4, 40.0)
    line = []
    for kh in (0.5, 0.96, 1.5, 2.0):
        R = reflection(kh)
        ok &= lo <= R <= hi
        line.append(f'kh {kh}: {100 * R:.1f} %')
    print(f'{name}: ' + ', '.join(line) + f' (allowed {100 * lo:g}-{100 * hi:g} %)')
sys.exit(0 if ok else 1)
PY
# the picture of the same (cases/verification/paddle_reflection.png is this one)
/usr/bin/python3 "$src/tools/paddle_reflection.py" --depth 0.4 --gauges 1 2 3 --end 40 \
    --series "generating side, broadband" "$work/generating.h5" --series "piston, broadband" "$work/piston.h5" \
    --series "none (a wall)" "$work/none.h5" --theory "the generating side's filter, linear theory" 0.5:3.0,1.0:4.1,2.0:4.1 \
    --out "$work/paddle_reflection.png"
