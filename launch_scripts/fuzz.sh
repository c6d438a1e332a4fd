#!/usr/bin/env bash
# Fuzzing (not part of CI): builds the project with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz/, and runs each libFuzzer target for a bounded time on
# its corpus (tests/fuzz/corpus/<target>, grown in place).  Fails on a crash, a hang (timeout per
# input) or a sanitizer report.
#
# Usage: launch_scripts/fuzz.sh [--seconds S]     (default 60 per target)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
seconds=60
while (($#)); do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    -h|--help) windloads_help 7; exit 0 ;;
    *) echo "fuzz.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
windloads_prepare  # the Debian packages the project needs
missing=()
for p in clang libclang-rt-14-dev; do dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p"); done
((${#missing[@]} == 0)) || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
build="$here/build-fuzz"
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWINDLOADS_FUZZ=ON \
    -DWINDLOADS_WERROR=OFF -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined" \
    -DCMAKE_C_FLAGS="-fsanitize=address,undefined" >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target fuzz_deck_yaml fuzz_section_samples
status=0
for target in deck_yaml section_samples; do
  corpus="$here/tests/fuzz/corpus/$target"
  mkdir -p "$corpus"
  echo "fuzz.sh: $target for $seconds s"
  "$build/fuzz_$target" -max_total_time="$seconds" -timeout=10 -max_len=4096 "$corpus" >"$build/fuzz_$target.log" 2>&1 || status=1
  tail -3 "$build/fuzz_$target.log"
done
exit "$status"
