#!/bin/sh
# The paper's forced oscillation end to end: `flume run cases/forced_oscillation.toml` and
# tools/forced_oscillation.py over the last 4 periods. The waves radiated from the caisson's two
# faces (split from the incoming ones over three gauges a side) agree within 5 % (measured
# +0.14 %); the mean power the walls put in, -<F_x u>, is at least the energy flux the two
# radiated waves carry away (linear, first harmonic) and within 20 % above it (measured +17 %: the
# mound's pores dissipate, the same case with a solid mound gives +10 %, and the first harmonic
# leaves out the harmonics' energy; README).
# usage: test_forced_oscillation.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
"$bin/flume" run "$src/cases/forced_oscillation.toml" --out "$work/flume.h5" --quiet
/usr/bin/python3 "$src/tools/forced_oscillation.py" "$work/flume.h5" --check-heights 0.05 --check-power-range 0.0 0.20
