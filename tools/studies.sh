#!/bin/bash
# Run the studies of cases/studies/ and write docs/studies.md with their tables and pictures.
#
#   tools/studies.sh [--quick] [--jobs N] [--bin build/bin] [--out runs/studies] [STUDY.toml ...]
#
# Each study runs with `coupler study` into OUT/NAME[-quick]/ (a rerun skips the runs that are
# done, so an interrupted set resumes); its study.md and study.png are copied to docs/studies/ and
# joined, in the order given (default: every study file), into docs/studies.md.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="$here/build/bin" out="runs/studies" quick="" jobs=1 files=()
cd "$here"  # study files named relative to the checkout, as the tables print them
while (($#)); do
  case "$1" in
    --quick) quick="--quick" ;;
    --jobs) jobs="$2"; shift ;;
    --bin) bin="$2"; shift ;;
    --out) out="$2"; shift ;;
    *) files+=("$1") ;;
  esac
  shift
done
if ((${#files[@]} == 0)); then
  files=(dambreak_refine dambreak_cfl regular_waves_refine dem_dt contact_stiffness packed_seeds
         packed_stiffness sq_search_tolerance coupling_window coupling_cycle paper_packs)
  files=("${files[@]/#/cases/studies/}")
  files=("${files[@]/%/.toml}")
fi
docs="$here/docs/studies"
mkdir -p "$docs"
{
  echo "# Studies: error against run time"
  echo
  echo "Made by \`tools/studies.sh ${quick}\` (\`coupler study\` on each file of cases/studies/;"
  echo "README, [Studies](../README.md#studies-coupler-study)). Wall seconds are those of the machine"
  echo "that ran them, at its load then: compare the runs of one table, not tables of two sessions."
  echo
} > "$here/docs/studies.md"
for f in "${files[@]}"; do
  name="$(basename "$f" .toml)${quick:+-quick}"
  "$bin/coupler" study "$f" $quick --jobs "$jobs" --out "$out/$name"
  cp "$out/$name/study.png" "$docs/$name.png"
  { cat "$out/$name/study.md"; echo; echo "![$name](studies/$name.png)"; echo; } >> "$here/docs/studies.md"
done
echo "wrote $here/docs/studies.md"
