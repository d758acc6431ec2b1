#!/bin/sh
# Standing waves on a vertical wall end to end: `flume run cases/verification/wall_pressure.toml`
# and tools/wall_pressure.py against Sainflou (1928; REFERENCES.md 3.4) over the last 8 periods:
# the total force under the crest and the trough and the pressure profile at the crest instant
# within 6 % (the issue asked 15 %). Measured with the step held over a period (the case's
# flume.time.dt_hold = 1.5 s): crest force -1.0 %, trough -0.9 %, profile RMS 4.3 % of rho g H;
# with the step following its limits +0.8 / -3.3 % and 8.5 % (the swinging step pumps the standing
# wave: README, the time step and standing waves). Goda's design force is printed beside them.
# usage: test_wall_pressure.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
"$bin/flume" run "$src/cases/verification/wall_pressure.toml" --out "$work/flume.h5" --quiet
/usr/bin/python3 "$src/tools/wall_pressure.py" "$work/flume.h5" --height 0.06 --period 1.5 --depth 0.4 --check 0.06
