#!/bin/sh
# The internal wave source end to end (cases/verification/wave_source.toml): the incident first
# harmonic over 6 periods at the peers' gauges (Mansard & Funke split, tools/wave_reflection.py)
# within 4 % of the target H = 0.08 m (measured -2.4 %, the generating side -0.7 %; -8.2 % with the
# source's flux scaled to the wave's total flux instead of its projection on the progressive
# mode: README), reflection below 5 % (1.3 %), the water budget closed to
# 1e-12 and the sources' water bounded (it oscillates with the source's phase, +-0.03 m^2, no
# drift: the last period's mean within 0.01 m^2 of zero).
# usage: test_wave_source.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
"$bin/flume" run "$src/cases/verification/wave_source.toml" --out "$work/flume.h5" --quiet
/usr/bin/python3 - "$work/flume.h5" "$src/tools" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
import h5py
import numpy as np
from waves_analysis import probe_reflection
f = h5py.File(sys.argv[1], "r")
r = probe_reflection(f, slice(1, 4), 1.5, 0.4, window=(10.0, 20.0))
dt = f["/diagnostics/time"][:]
src = np.cumsum(f["/diagnostics/source"][:])
vol = f["/diagnostics/volume"][:]
budget = (vol[-1] - vol[0] - src[-1] - np.sum(f["/diagnostics/vof_clipped"][:])) / vol[0]
late = src[dt > 18.5]
print(f"Hi {r.Hi:.5f} m ({100 * (r.Hi / 0.08 - 1):+.2f} % of 0.08), Kr {r.Kr:.4f}, sources {src[-1]:.4f} m^2 "
      f"(last period's mean {late.mean():.4f}), budget {budget:.2e}")
ok = abs(r.Hi / 0.08 - 1) < 0.04 and r.Kr < 0.05 and abs(late.mean()) < 0.01 and abs(budget) < 1e-9
sys.exit(0 if ok else 1)
PY
