#!/usr/bin/env bash
# Installs what is missing (Debian packages, as root), configures and builds windloads.
# Incremental: a second run only rebuilds what changed.  Usage: launch_scripts/setup.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

packages=(build-essential gfortran cmake pkg-config cyclonedds-dev cyclonedds-tools libeigen3-dev libyaml-cpp-dev
          libgtest-dev libgmock-dev libbenchmark-dev python3-numpy python3-matplotlib python3-scipy
          pybind11-dev python3-dev python3-pytest
          libcpp-httplib-dev nlohmann-json3-dev chromium chromium-driver python3-selenium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then echo "setup: run as root to install packages" >&2; exit 1; fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$build" -j "$(nproc)"
