#!/usr/bin/env bash
# Generates a wind field offline (windloads-gust --csv) for a span and a wind config, and writes
# PNG plots of its PSDs and coherences against the targets and a table of its statistics.
#
# Usage: launch_scripts/wind_report.sh [--span FILE] [--wind FILE] [--duration S] [--out DIR]
#   --span FILE      section positions and mean speeds (default config/spans/akashi_8_turbulent.yaml)
#   --wind FILE      wind config (default: the span's gust.wind)
#   --duration S     seconds of field (default 7200)
#   --out DIR        output folder (default out/wind_report)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
span="$here/config/spans/akashi_8_turbulent.yaml"
wind=()
duration=7200
out=""
while (($#)); do
  case "$1" in
    --span) span="$2"; shift 2 ;;
    --wind) wind=(--wind "$2"); shift 2 ;;
    --duration) duration="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) windloads_help 10; exit 0 ;;
    *) echo "wind_report.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
windloads_prepare
out="${out:-$out_root/wind_report}"
mkdir -p "$out"
"$bin/windloads-gust" --span "$span" "${wind[@]}" --csv "$out" --duration "$duration"
/usr/bin/python3 "$plots/plot_wind.py" "$out" | tee "$out/wind_statistics.txt"
