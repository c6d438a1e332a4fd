#!/usr/bin/env bash
# Flutter of a section, two ways: the frequency-domain flutter speed (windloads-flutter) and a
# sweep of time-domain coupled simulations over DDS (one section node, windloads-solver with
# implicit coupling) whose free-decay damping crosses zero at the onset.  Plots the response
# histories and the damping against wind speed (PNG) and prints both speeds.
#
# Usage: launch_scripts/flutter.sh [--deck NAME] [--structure FILE] [--factors LIST] [--seconds S]
#                                  [--out DIR] [--domain N]
#   --deck NAME        deck in config/decks (default tsurumi)
#   --structure FILE   section oscillator (default config/structures/tsurumi_section.yaml)
#   --factors LIST     speeds as fractions of the frequency-domain flutter speed
#                      (default 0.9,0.95,0.98,1.02,1.05,1.1)
#   --seconds S        simulated time per speed (default 70)
#   --out DIR          (default out/flutter)
#   --domain N         DDS domain id (default 0)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
deck=tsurumi
structure="$here/config/structures/tsurumi_section.yaml"
factors="0.9,0.95,0.98,1.02,1.05,1.1"
seconds=70
out="$here/out/flutter"
domain=0
while (($#)); do
  case "$1" in
    --deck) deck="$2"; shift 2 ;;
    --structure) structure="$2"; shift 2 ;;
    --factors) factors="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    -h|--help) windloads_help 17; exit 0 ;;
    *) echo "flutter.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
windloads_prepare
mkdir -p "$out"
"$bin/windloads-flutter" --deck "$deck" --structure "$structure" --speed-min 5 --speed-max 400 --table 0 \
  --csv "$out/frequency_domain.csv" | tee "$out/frequency_domain.txt"
uf=$(sed -n 's/^flutter_speed=//p' "$out/frequency_domain.txt")
[[ -n "$uf" ]] || { echo "flutter.sh: no flutter speed in the frequency domain" >&2; exit 1; }
steps=$(awk -v s="$seconds" 'BEGIN { printf "%d", s / 0.01 }')
echo "speed,damping,frequency" >"$out/time_domain.csv"
for f in ${factors//,/ }; do
  U=$(awk -v f="$f" -v u="$uf" 'BEGIN { printf "%.4f", f * u }')
  run="$out/U_$U"
  mkdir -p "$run"
  cat >"$run/span.yaml" <<YAML
name: flutter_$U
dds: {domain_id: $domain}
time_step: 0.01
steps: $steps
motion: {kind: harmonic, amplitude: 0, frequency_hz: 1}
sections:
  - {id: 1, y: 0, deck: $deck, influence_length: 1, mean_wind_speed: $U}
YAML
  sed -i "s|deck: $deck,|deck: $here/config/decks/$deck.yaml,|" "$run/span.yaml"
  WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" --span "$run/span.yaml" --out "$run" \
    --solver "--structure $structure --coupling implicit --out $run/response.csv" | grep "windloads-solver:" || true
  d=$("$bin/windloads-flutter" --decay "$run/response.csv")
  damping=$(sed -n 's/.*damping=\([^ ]*\).*/\1/p' <<<"$d")
  frequency=$(sed -n 's/.*frequency=\([^ ]*\).*/\1/p' <<<"$d")
  echo "U = $U m/s: damping $damping, frequency $frequency Hz"
  echo "$U,$damping,$frequency" >>"$out/time_domain.csv"
done
/usr/bin/python3 "$here/src/tools/plot_flutter.py" "$out" "$uf"
