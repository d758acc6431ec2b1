#!/bin/bash
# How the coupling's window and scheme change the caisson's motion through one violent stretch of
# a coupled run: the case runs to --from (default 18 s: the paper's case just before its first big
# sliding wave) once, then branches from that checkpoint (`coupler run --restart BASE/ --out NEW/`)
# with each setting to --to (default 20.6 s), and prints a table of the caisson's sliding,
# settlement and tilt at a few instants and each branch's cost per simulated second, and draws them.
#
#   tools/window_study.sh [--case cases/takayama2004.toml] [--out runs/window_study] [--bin build/bin]
#                         [--from 18] [--to 20.6] [--set KEY=VALUE]... [SETTING]...
#
# A SETTING is NAME:KEY=VALUE;KEY=VALUE (the branch's overrides, ';' between them: a value may hold
# commas); without any, the ones below (the case's own numerics and others around them).
# --set goes to every run (the base too). Each run keeps its folder; a rerun skips finished ones.
# A branch repeats the base to the bit up to its checkpoint; "parallel-2ms" (the case's own
# numerics) is the base continued, and "parallel-2ms-tol1e-10" the same with the pressure solve's
# tolerance moved: a perturbation of round-off size, the scatter the others are to be read against.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
case_file="cases/takayama2004.toml" out="runs/window_study" bin="$here/build/bin" from=18 to=20.6
sets=() settings=()
while (($#)); do
  case "$1" in
    --case) case_file="$2"; shift ;;
    --out) out="$2"; shift ;;
    --bin) bin="$2"; shift ;;
    --from) from="$2"; shift ;;
    --to) to="$2"; shift ;;
    --set) sets+=(--set "$2"); shift ;;
    -*) echo "window_study.sh: unknown option $1" >&2; exit 2 ;;
    *) settings+=("$1") ;;
  esac
  shift
done
if ((${#settings[@]} == 0)); then
  settings=(
    "parallel-0.25ms:coupling.max_window=0.00025"
    "parallel-0.5ms:coupling.max_window=0.0005"
    "parallel-1ms:coupling.max_window=0.001"
    "parallel-2ms:coupling.max_window=0.002"
    "parallel-2ms-tol1e-10:coupling.max_window=0.002;flume.solver.tolerance=1e-10"
    "parallel-1ms-no-sideways-added-mass:coupling.max_window=0.001;coupling.added_mass=[0,1000,5]"
    "parallel-2ms-no-sideways-added-mass:coupling.max_window=0.002;coupling.added_mass=[0,1000,5]"
    "serial-1ms:coupling.scheme=serial;coupling.max_window=0.001"
    "implicit-1ms:coupling.scheme=implicit;coupling.added_mass=[0,0,0];coupling.max_window=0.001"
    "implicit-2ms:coupling.scheme=implicit;coupling.added_mass=[0,0,0];coupling.max_window=0.002"
  )
fi
cd "$here"
mkdir -p "$out"
# the base: the case to --from
base="$out/base"
if [[ ! -f "$base/.done" ]]; then
  rm -rf "$base"
  echo "== base: $case_file to t = $from s"
  # a checkpoint every 100 windows: the branches start within 100 windows of --from
  "$bin/coupler" run "$case_file" --out "$base" --set run.end_time="$from" --set coupling.checkpoint_interval=100 \
    "${sets[@]}" --quiet
  touch "$base/.done"
fi
names=()
for s in "${settings[@]}"; do
  name="${s%%:*}" keys="${s#*:}"
  names+=("$name")
  dir="$out/$name"
  if [[ -f "$dir/.done" ]]; then echo "== $name: done before, kept"; continue; fi
  rm -rf "$dir"
  over=()
  IFS=';' read -ra kv <<< "$keys"
  for k in "${kv[@]}"; do over+=(--set "$k"); done
  echo "== $name: ${over[*]}"
  t0=$SECONDS
  if "$bin/coupler" run "$case_file" --restart "$base" --out "$dir" --set run.end_time="$to" "${sets[@]}" "${over[@]}" --quiet; then
    echo "$((SECONDS - t0)) s wall" > "$dir/.done"
  else
    mkdir -p "$dir"
    echo "failed after $((SECONDS - t0)) s wall" > "$dir/.done"
  fi
done
/usr/bin/python3 - "$out" "$from" "$to" "${names[@]}" <<'PY'
import os, sys
import h5py, numpy as np
out, t_from, t_to, names = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4:]
instants = np.round(np.linspace(t_from + 0.2 * (t_to - t_from), t_to, 5), 3)
print(f"caisson x (mm), y (mm), theta (mrad) from the drawn pose; cost a simulated second from {t_from:g} s")
head = "| branch | " + " | ".join(f"t = {t:g} s" for t in instants) + " | flume s/s | DEM s/s | passes/window | how it ended |"
print(head)
print("|" + "---|" * (head.count("|") - 1))
for n in names:
    d = os.path.join(out, n)
    try:
        with h5py.File(os.path.join(d, "dem.h5"), "r") as f:
            t, p = f["caisson/time"][...], f["caisson/position"][...]
        with h5py.File(os.path.join(d, "coupling.h5"), "r") as f:
            w = f["windows"]
            wt = w["time"][...]
            m = wt > t_from
            span = max(wt[m][-1] - t_from, 1e-12) if m.any() else 1e-12
            fs, ds = w["flume_seconds"][...][m].sum() / span, w["dem_seconds"][...][m].sum() / span
            passes = w["iterations"][...][m].mean() if m.any() else float("nan")
    except (OSError, KeyError) as e:
        print(f"| {n} | (no output: {e}) |")
        continue
    cells = []
    for T in instants:
        i = min(np.searchsorted(t, T - 1e-9), len(t) - 1)
        cells.append("%.1f, %.1f, %.1f" % tuple(p[i, :3] * 1000) if t[-1] >= T - 1e-6 else "-")
    ended = open(os.path.join(d, ".done")).read().strip() if os.path.exists(os.path.join(d, ".done")) else "?"
    print(f"| {n} | " + " | ".join(cells) + f" | {fs:.1f} | {ds:.1f} | {passes:.2f} | {ended} |")
PY
files=()
for n in "${names[@]}"; do files+=("$out/$n/dem.h5"); done
/usr/bin/python3 tools/dem_caisson.py "${files[@]}" --label "${names[@]}" --plot "$out/window_study.png" > /dev/null \
  && echo "wrote $out/window_study.png"
