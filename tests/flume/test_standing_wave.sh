#!/bin/sh
# A partial standing wave keeps its heights when the step is held (cases/verification/
# standing_wave.toml: airy H 0.01 m, T 1.5 s, h 0.4 m, a wall at 12 m, 101 gauges from 1 to 11 m,
# flume.time.dt_hold = 1.5 s). The gauges' first harmonic over 30-40 s, split into right- and
# left-going waves in groups of 13 gauges (tools/split_along.py). A wall reflects everything and the
# laminar decay over 8 m is ~0.1 % (the boundary layers of a 0.4 m deep tank, Hunt 1952), so:
# - the right-going height changes by less than 1.5 % from the first group (x 1.6 m) to the last
#   (9.4 m) (measured +0.24 %);
# - at the first group the left-going wave is the right-going one within 3 % (0.999);
# - the right-going height is the target's within 3 % (+1.0 %).
# The same case with the step following its limits (dt_hold = 0) is run beside it and printed: the
# step swings 17 % at twice the wave's frequency and the incident wave grows (+4.7 %, left / right
# 1.09; README, the time step and standing waves). Not asserted: it documents what the hold is for.
# usage: test_standing_wave.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
"$bin/flume" run "$src/cases/verification/standing_wave.toml" --out "$work/held.h5" --quiet
"$bin/flume" run "$src/cases/verification/standing_wave.toml" --out "$work/follows.h5" --quiet \
    --set flume.time.dt_hold=0
/usr/bin/python3 "$src/tools/split_along.py" "$work/held.h5" "$work/follows.h5" --period 1.5 --depth 0.4 \
    --window 30 40 --labels "the step held (dt_hold 1.5 s)" "the step follows its limits" --target 0.01 \
    --plot "$work/standing_wave.png"
/usr/bin/python3 - "$work" "$src/tools" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
import split_along
x, hr, hl = split_along.along(f'{sys.argv[1]}/held.h5', 1.5, 0.4, (30.0, 40.0), 13)
growth, ratio, error = hr[-1] / hr[0] - 1, hl[0] / hr[0], hr[0] / 0.01 - 1
print(f'held: right-going {100 * growth:+.2f} % from x {x[0]:.1f} to {x[-1]:.1f} m (allowed 1.5 %), '
      f'left / right {ratio:.3f} (allowed 0.97-1.03), right-going {100 * error:+.2f} % of the target (allowed 3 %)')
sys.exit(0 if abs(growth) < 0.015 and 0.97 <= ratio <= 1.03 and abs(error) < 0.03 else 1)
PY
