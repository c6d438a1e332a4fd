#!/usr/bin/env bash
# The offline validation: installs what is missing, builds, and runs the thesis' chapter VII
# validation in-process (Akashi and Tsurumi, both inputs, k = 0.2, 0.5, 1, exact and thesis
# schemes), printing the table beside the thesis' numbers and writing CSV and PNG plots.
# Usage: launch_scripts/validate_offline.sh [--out DIR] [other windloads-validate options]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
out=""
args=()
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    -h|--help) windloads_help 6; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
windloads_prepare
out="${out:-$out_root/validation}"
mkdir -p "$out"
"$bin/windloads-validate" --csv "$out/validation.csv" --plots "$out" "${args[@]}"
echo "table: $out/validation.csv"
