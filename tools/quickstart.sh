#!/usr/bin/env bash
# From a fresh Debian 12 machine to a result: installs what is missing, builds, then
#   tools/quickstart.sh run    runs the paper's case, cases/takayama2004.toml, into runs/takayama2004/
#   tools/quickstart.sh test   runs the default test labels (unit and quick)
# Run again on a ready machine, it skips what is done (packages present, build up to date).
set -euo pipefail
cd "$(dirname "$0")/.."

what=${1:-}
if [[ $what != run && $what != test ]]; then
  echo "usage: tools/quickstart.sh run|test" >&2
  exit 2
fi

packages=(build-essential cmake ninja-build git pkg-config
  libeigen3-dev libboost-dev libhdf5-dev hdf5-tools libtoml11-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-h5py python3-numpy python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "== installing: ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then
    if ! command -v sudo >/dev/null; then
      echo "tools/quickstart.sh: these Debian packages are missing and installing them needs root:" >&2
      echo "  apt-get install ${missing[*]}" >&2
      exit 1
    fi
    sudo="sudo"
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

echo "== building (build/, Release)"
if [[ ! -f build/build.ninja ]]; then
  cmake --preset release >/dev/null
fi
if [[ $what == run ]]; then  # the three programs only: the tests are built by `test`
  cmake --build --preset release -j "$(nproc)" --target coupler flume dem
else
  cmake --build --preset release -j "$(nproc)"
fi

if [[ $what == test ]]; then
  echo "== tests: labels unit and quick (the long ones: ctest --test-dir build -L verification)"
  exec ctest --test-dir build -L 'unit|quick' --output-on-failure -j 2
fi

# the packed mound is committed (cases/takayama2004_mound.h5); packed again here if it is missing
mound=cases/takayama2004_mound.h5
if [[ ! -f $mound ]]; then
  echo "== packing the mound of cases/takayama2004.toml into $mound (about 30 s)"
  build/bin/dem pack cases/takayama2004.toml --quiet --out "$mound"
fi

run=runs/takayama2004
echo "== running cases/takayama2004.toml into $run/"
build/bin/coupler run cases/takayama2004.toml --out "$run"
/usr/bin/python3 tools/plot_run.py "$run"
