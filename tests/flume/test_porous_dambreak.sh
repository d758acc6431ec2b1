#!/bin/sh
# The porous dam breaks end to end: `flume run` on the two cases and tools/porous_dambreak.py
# against the measured surfaces (REFERENCES.md 8.2). Lin (1998), h = 0.35 m, is the calibration
# case of the van Gent coefficients (alpha 500, beta 2: RMS 10.5 mm over 167 points at 5 mm cells;
# a sweep alpha 250-1000, beta 1-3 finds its minimum 10.2 mm at beta 1.75); Liu et al. (1999),
# h = 0.24 m, is predicted with them (7.9 mm over 360 points). Bounds 12 and 9 mm: a tenth above
# what was measured, far below the 17-21 mm of a resistance half or 1.5x as strong (the sweep).
# usage: test_porous_dambreak.sh BIN_DIR SOURCE_DIR WORK_DIR
set -e
bin=$1 src=$2 work=$3
mkdir -p "$work"
"$bin/flume" run "$src/cases/verification/porous_dambreak_lin1998.toml" --out "$work/lin.h5" --quiet
/usr/bin/python3 "$src/tools/porous_dambreak.py" "$work/lin.h5" \
  "$src/cases/verification/data/porous_dambreak_lin1998_crushed_rock_h035.csv" --check 12
"$bin/flume" run "$src/cases/verification/porous_dambreak_liu1999.toml" --out "$work/liu.h5" --quiet
/usr/bin/python3 "$src/tools/porous_dambreak.py" "$work/liu.h5" \
  "$src/cases/verification/data/porous_dambreak_liu1999_crushed_rock_h024.csv" --check 9
