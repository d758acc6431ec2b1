#!/bin/bash
# The paper's Fig. 7 four ways: caisson sliding against time for the paper's case
# (cases/takayama2004.toml) run
#   two-way       coupled, the flume feels the caisson's motion (the case as it is)
#   one-way       the flume's pressures drive the DEM, the flume's caisson stays still
#   rigid-replay  the rigid-mound variant driven by the one-way run's recorded pressures (--replay)
#   model-wave    the rigid mound under the synthetic model wave (cases/model_wave.toml), its first
#                 wave where the one-way run's first push begins, waves to the end
# and one plot of the four (sliding, settlement, tilt, force) with a per-wave table of peak and
# residual sliding (tools/dem_caisson.py --waves).
#
#   tools/fig7.sh [--out runs/fig7] [--bin build/bin] [--set KEY=VALUE]...
#
# --set goes to every run (e.g. --set run.end_time=30). Each run keeps its folder under OUT/; a
# rerun skips the runs that finished (OUT/NAME/.done), so an interrupted set resumes. Writes
# OUT/fig7.png and OUT/fig7.md.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="$here/build/bin" out="runs/fig7" sets=()
while (($#)); do
  case "$1" in
    --out) out="$2"; shift ;;
    --bin) bin="$2"; shift ;;
    --set) sets+=(--set "$2"); shift ;;
    *) echo "fig7.sh: unknown argument $1 (--out DIR, --bin DIR, --set KEY=VALUE)" >&2; exit 2 ;;
  esac
  shift
done
cd "$here"
mkdir -p "$out"
period=2.0  # the case's [flume.wave] period
once() {  # once NAME COMMAND...: run unless OUT/NAME/.done exists
  local name="$1"; shift
  if [[ -f "$out/$name/.done" ]]; then echo "== $name: done before, kept"; return; fi
  echo "== $name: $*"
  mkdir -p "$out/$name"
  local t0=$SECONDS
  "$@"
  echo "$((SECONDS - t0)) s wall" > "$out/$name/.done"
}
paper=cases/takayama2004.toml
once two-way "$bin/coupler" run "$paper" --out "$out/two-way/" "${sets[@]}" --quiet
once one-way "$bin/coupler" run "$paper" --set coupling.mode=one-way --out "$out/one-way/" "${sets[@]}" --quiet
once rigid-replay "$bin/dem" run "$paper" --set dem.mound.model=rigid --replay "$out/one-way/run.h5" \
  --out "$out/rigid-replay/dem.h5" "${sets[@]}" --quiet
# the model wave's waves start where the one-way run's first push begins, and run to its end
read -r start end < <(/usr/bin/python3 - "$out/one-way/dem.h5" "$period" <<'PY'
import sys
sys.path.insert(0, 'tools')
import dem_caisson
t, pos, force, _ = dem_caisson.read(sys.argv[1])
s = dem_caisson.wave_starts(t, force[:, 0], float(sys.argv[2]))
print(f'{t[s[0]] if s else 0.0:.6g} {t[-1]:.6g}')
PY
)
once model-wave "$bin/dem" run cases/model_wave.toml --set run.end_time="$end" --set dem.model_wave.start="$start" \
  --set dem.model_wave.waves=0 --out "$out/model-wave/dem.h5" --quiet
/usr/bin/python3 tools/dem_caisson.py "$out"/{two-way,one-way,rigid-replay,model-wave}/dem.h5 \
  --label two-way one-way "rigid mound, one-way pressures" "rigid mound, model wave" \
  --waves "$period" --table "$out/fig7.md" --plot "$out/fig7.png"
