#!/bin/sh
# Cost of the porous zones and the caisson's panels (a table, not a timed test; ctest -L bench -V):
# the paper's scene with waves to 20 s with its mound porous and solid (the caisson's 80 panels
# written every step in both), us per cell-update (CPU) as the flume reports it, and the steps; the
# Lin (1998) porous dam break beside it (without its block the dam break is another flow, a
# splash of 10x the steps: no pair).
# usage: bench_porous.sh BIN_DIR SOURCE_DIR [WORK_DIR]
set -e
bin=$1 src=$2 work=${3:-/tmp/bench_porous}
mkdir -p "$work"
# the paper's scene with its mound solid: the porous zone replaced by an obstacle of the same outline
sed -e 's/^\[\[flume.porous\]\].*/[[flume.obstacle]]/' -e '/^porosity = \|^diameter = \|^inertia = \|^law = \|^alpha = \|^beta = /d' \
  -e 's|^file = "takayama2004_mound.h5"|file = "'"$src"'/cases/takayama2004_mound.h5"|' \
  "$src/cases/takayama2004.toml" > "$work/waves_solid.toml"
run() {  # name case-file extra-args...
  name=$1; case=$2; shift 2
  line=$("$bin/flume" run "$case" --out "$work/$name.h5" "$@" 2>&1 | grep 'steps, wall')
  steps=$(echo "$line" | sed -E 's/.*\] ([0-9]+) steps.*/\1/')
  cpu=$(echo "$line" | sed -E 's/.*CPU ([0-9.]+) s,.*/\1/')
  us=$(echo "$line" | sed -E 's/.* ([0-9.]+) us per cell-update.*/\1/')
  printf '| %s | %s | %s | %s | %s |\n' "$name" "$steps" "$cpu" "$us" "$(cut -d' ' -f1 /proc/loadavg)"
}
echo "| scene | steps | CPU s | us/cell-update (CPU) | load avg |"
echo "|---|---|---|---|---|"
run dambreak_porous "$src/cases/verification/porous_dambreak_lin1998.toml"
run waves_porous_mound "$src/cases/takayama2004.toml" --set run.end_time=20
run waves_solid_mound "$work/waves_solid.toml" --set run.end_time=20
