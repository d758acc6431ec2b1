#!/bin/sh
# The radiating right side end to end: the peers' tank (cases/verification/regular_waves.toml,
# Stokes II H 0.08 m, T 1.5 s, kh 0.96) with the side in place of the damping zone (the case's
# [[flume.damping]] table left out of a copy). Its absorber is tuned to the wave's period and
# answers the surface extrapolated to the end of the step (flume/boundary_radiating.cpp). Checks:
# reflection (Mansard & Funke over 14-20 s at the gauges 3.01, 3.27, 3.71 m) below 2 % (measured
# 0.55 %; 4.1 % when the absorbers answered the surface at the step's start, 6.6 % with the
# shallow-water gain sqrt(g/h) as well); the incident height within 2 % of 0.08 m (-0.90 %); no
# drift of the water: the mean over each period of the water let in through the sides the same
# over the last five periods (12.5-20 s) to 1e-3 m^2 (0.1 mm of level over the 9 m tank; measured
# 2.3e-4: after the front has passed, about 0.005 m^2 left once, it stays). The end value alone
# swings +-0.03 m^2 with the wave's phase (it made a "2.4 mm rise in 20 s" of an earlier
# measurement).
# With periods after the directories (verification): linear waves (airy, H 0.02 m) of each period
# over 45 s, the split over 35-45 s: Kr below 2 % and the incident height within 3 % (measured at
# T 2.639 / 1.089 / 0.914 s, kh 0.5 / 1.5 / 2.0: Kr 0.30 / 0.96 / 1.29 %, incident -0.5 / -1.2 /
# -2.0 %; at the step's start 1.77 / 5.72 / 7.85 %). The linear theory of the tuned absorber with
# its gauge at the paddle is exact at its period: what is left is the flume's.
# usage: test_radiating.sh BIN_DIR SOURCE_DIR WORK_DIR [PERIOD ...]
set -e
bin=$1 src=$2 work=$3
shift 3
mkdir -p "$work"
/usr/bin/python3 "$src/tests/flume/radiating_tank.py" "$src/cases/verification/regular_waves.toml" "$work/radiating.toml"
grep -q 'right = "radiating"' "$work/radiating.toml"
if [ $# -gt 0 ]; then
  status=0
  for T in "$@"; do
    "$bin/flume" run "$work/radiating.toml" --out "$work/linear_$T.h5" --quiet --set flume.wave.theory=airy \
        --set flume.wave.height=0.02 --set flume.wave.period="$T" --set run.end_time=45
    /usr/bin/python3 - "$work/linear_$T.h5" "$src/tools" "$T" <<'PY' || status=1
import sys
sys.path.insert(0, sys.argv[2])
import h5py
from waves_analysis import probe_reflection
T = float(sys.argv[3])
r = probe_reflection(h5py.File(sys.argv[1], "r"), slice(1, 4), T, 0.4, window=(35.0, 45.0))
print(f"T {T} s: Hi {r.Hi:.5f} m ({100 * (r.Hi / 0.02 - 1):+.2f} %), Kr {r.Kr:.4f}")
sys.exit(0 if r.Kr < 0.02 and abs(r.Hi / 0.02 - 1) < 0.03 else 1)
PY
  done
  exit $status
fi
"$bin/flume" run "$work/radiating.toml" --out "$work/flume.h5" --quiet
/usr/bin/python3 - "$work/flume.h5" "$src/tools" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
import h5py
import numpy as np
from waves_analysis import probe_reflection
f = h5py.File(sys.argv[1], "r")
r = probe_reflection(f, slice(1, 4), 1.5, 0.4, window=(14.0, 20.0))
dt = f["/diagnostics/time"][:]
step = f["/diagnostics/dt"][:]
let_in = np.cumsum(f["/diagnostics/inflow"][:])
T = 1.5
means = []
for k in range(int(dt[-1] / T)):
    m = (dt >= k * T) & (dt < (k + 1) * T)
    means.append(np.average(let_in[m], weights=step[m]))
late = means[-5:]
drift = max(late) - min(late)
print(f"Hi {r.Hi:.5f} m ({100 * (r.Hi / 0.08 - 1):+.2f} %), Kr {r.Kr:.4f}; per-period mean of the water let in "
      f"over the last five periods {min(late):.5f} .. {max(late):.5f} m^2 (spread {drift:.2e})")
ok = r.Kr < 0.02 and abs(r.Hi / 0.08 - 1) < 0.02 and drift < 1e-3
sys.exit(0 if ok else 1)
PY
