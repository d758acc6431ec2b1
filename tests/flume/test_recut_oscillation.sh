#!/bin/sh
# The paper's forced oscillation (cases/forced_oscillation.toml, u = 0.15 sin(2 pi t / 2) m/s: the
# caisson travels 0.095 m, 4.75 of its 0.02 m cells) with the caisson re-cut as it moves
# (flume.caisson.recut) against the small-displacement run (its walls in their cells): at these
# amplitudes the two are the same physics, so the panel force Fx over the last 4 periods agrees
# within 10 % RMS of the small-displacement run's (measured 4.9 %, README: the caisson and its
# panels),
# the run re-cuts (at least 40 times: 10 a period), has no NaN and closes its volume budget to
# 1e-12. usage: test_recut_oscillation.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
"$bin/flume" run "$src/cases/forced_oscillation.toml" --out "$work/recut.h5" --quiet --set flume.caisson.recut=true
"$bin/flume" run "$src/cases/forced_oscillation.toml" --out "$work/fixed.h5" --quiet
/usr/bin/python3 "$src/tools/recut_compare.py" "$work/recut.h5" "$work/fixed.h5" --check-force 0.10 \
  --check-budget 1e-12 --min-recuts 40
