#!/bin/bash
# The window round trip at 8, 512 and 8192 panels, as a Markdown table (microseconds, median /
# p99, a window = N pressures one way and N velocities u, v back, every value checked):
#   coupler bench, window logic in the coupler process (`--layout coordinator`, as `coupler run`);
#   coupler bench, window logic in the solvers (`--layout in-solver`, the coupler supervising);
#   the floor: two processes, one shared mapping, a bounded spin then a futex (bench_shm_floor);
#   preCICE 3.4.1 (sockets on loopback), when PRECICE_PINGPONG names a build of a two-participant
#   ping-pong (same payload check, one scalar per vertex each way) and PRECICE_CONFIG its
#   configuration; the scheme's explicit variant (serial-explicit / parallel-explicit).
# A second table: the same exchange with each side's window work modelled (a busy loop; FLUME_US,
# DEM_US), what each layout adds to a window of the small coupled case.
# The load average (1, 5, 15 min) is printed before and after: the 2 cores are shared, and a
# woken process that finds them busy waits up to a scheduler tick (4 ms here), so each cell is the
# run with the lowest median of REPEATS runs, the four kinds interleaved.
# usage: bench_exchange.sh [BUILD_DIR=build] [SCHEME=parallel] [WINDOWS=20000] [REPEATS=3]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd); SRC=$(cd "$HERE/../.." && pwd)
BUILD=${1:-$SRC/build}; SCHEME=${2:-parallel}; WINDOWS=${3:-20000}; REPEATS=${4:-3}
COUPLER=$BUILD/bin/coupler; FLOOR=$BUILD/tests/bench_shm_floor
WORK=$(mktemp -d /tmp/coupler_bench.XXXXXX); trap 'rm -rf "$WORK"' EXIT

cell() { sed -n 's/^panels [0-9]* median_us \([0-9.]*\) p99_us \([0-9.]*\)$/\1 \2/p'; }
precice() {  # n -> "median p99" of preCICE's window, A's view
  [ -x "${PRECICE_PINGPONG:-}" ] && [ -f "${PRECICE_CONFIG:-}" ] || { echo "- -"; return; }
  local n=$1 run=$WORK/precice warm=2000
  rm -rf "$run"; mkdir -p "$run"
  sed -e "s/<max-time-windows value=\"[0-9]*\"/<max-time-windows value=\"$((warm + WINDOWS + 1))\"/" \
      -e "s/serial-explicit/$SCHEME-explicit/g" "$PRECICE_CONFIG" > "$run/precice-config.xml"
  (cd "$run" && "$PRECICE_PINGPONG" --config precice-config.xml --participant B --n "$n" > B.out 2> B.err) &
  local b=$!
  (cd "$run" && "$PRECICE_PINGPONG" --config precice-config.xml --participant A --n "$n" --warmup $warm \
      --scheme "$SCHEME" 2> A.err) | awk -F'\t' '$2 ~ /-window$/ {print $7, $9}'
  wait $b
}
fmt() { echo "$1 / $2"; }
ratio() { /usr/bin/python3 -c "import sys; a, b = sys.argv[1:]; print('-' if '-' in (a, b) else f'{float(a) / float(b):.1f}')" "$1" "$2"; }

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg); scheme $SCHEME; $WINDOWS windows timed; best median of $REPEATS runs"
echo
echo "| panels | coupler, coordinator layout | coupler, in-solver layout | floor (2 processes, shm) | preCICE 3.4.1 ($SCHEME-explicit) | preCICE / in-solver | in-solver / floor |"
echo "|---|---|---|---|---|---|---|"
best() {  # "median p99" lines -> the one with the lowest median ("- -" if none)
  sort -g | head -1 | grep . || echo "- -"
}
for n in 8 512 8192; do
  : > "$WORK/c"; : > "$WORK/i"; : > "$WORK/f"; : > "$WORK/p"
  for _ in $(seq "$REPEATS"); do
    "$COUPLER" bench --panels $n --windows "$WINDOWS" --scheme "$SCHEME" --layout coordinator | cell >> "$WORK/c"
    "$COUPLER" bench --panels $n --windows "$WINDOWS" --scheme "$SCHEME" --layout in-solver | cell >> "$WORK/i"
    "$FLOOR" --panels $n --windows "$WINDOWS" | cell >> "$WORK/f"
    precice $n | grep -v -- - >> "$WORK/p" || true
  done
  read -r cm cp < <(best < "$WORK/c"); read -r im ip < <(best < "$WORK/i")
  read -r fm fp < <(best < "$WORK/f"); read -r pm pp < <(best < "$WORK/p")
  echo "| $n | $(fmt "$cm" "$cp") | $(fmt "$im" "$ip") | $(fmt "$fm" "$fp") | $(fmt "$pm" "$pp") | $(ratio "$pm" "$im") | $(ratio "$im" "$fm") |"
done

# The same with each side's window modelled as in cases/verification/coupled_caisson.toml (80
# panels; the flume ~3 ms of work a window, the DEM ~0.13 ms): what the layout adds to a window.
FLUME_US=${FLUME_US:-3000}; DEM_US=${DEM_US:-130}; MODEL_WINDOWS=${MODEL_WINDOWS:-1000}
echo
echo "With work: 80 panels, the flume $FLUME_US us and the DEM $DEM_US us a window, $MODEL_WINDOWS windows; load $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| scheme | layout | window, median / p99 (us) | added to the window's work (median, us) |"
echo "|---|---|---|---|"
for scheme in parallel serial; do
  for layout in coordinator in-solver; do
    : > "$WORK/m"
    for _ in $(seq "$REPEATS"); do
      "$COUPLER" bench --panels 80 --windows "$MODEL_WINDOWS" --scheme $scheme --layout $layout \
          --flume-us "$FLUME_US" --dem-us "$DEM_US" | cell >> "$WORK/m"
    done
    read -r mm mp < <(best < "$WORK/m")
    work=$FLUME_US; [ $scheme = serial ] && work=$((FLUME_US + DEM_US))
    echo "| $scheme | $layout | $(fmt "$mm" "$mp") | $(/usr/bin/python3 -c "print(f'{$mm - $work:.0f}')") |"
  done
done
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
