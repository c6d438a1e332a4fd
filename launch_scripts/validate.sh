#!/usr/bin/env bash
# The thesis' chapter VII validation through the network: for each reduced frequency and memory
# scheme, a span of one section process per deck and input (Akashi, Tsurumi; rotation, heave)
# driven by the forced-motion node in lock-step, recorded, then analysed like the offline
# windloads-validate (same CSV columns, same plots). Every recorded load is replayed through the
# in-process model first: a relative difference above 1e-12 fails the run.
#
# Usage: launch_scripts/validate.sh [--out DIR] [--csv FILE] [--k LIST] [--scheme LIST] [--domain N]
#   --out DIR      work and plot folder (default out/network_validation)
#   --csv FILE     the result table (default DIR/validation.csv)
#   --k LIST       reduced frequencies (default 0.2,0.5,1)
#   --scheme LIST  exact, thesis or both (default exact,thesis)
#   --domain N     DDS domain id (default 0)
# The exact scheme needs s ~ 1400 (about 140 000 lock-step steps) per k for Akashi's slow terms
# to fade: a few minutes in all.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
out=""
csv=""
ks="0.2,0.5,1"
schemes="exact,thesis"
domain=0
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --csv) csv="$2"; shift 2 ;;
    --k) ks="$2"; shift 2 ;;
    --scheme) schemes="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    -h|--help) windloads_help 17; exit 0 ;;
    *) echo "validate.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
windloads_prepare
out="${out:-$out_root/network_validation}"
csv="${csv:-$out/validation.csv}"
runs="$out/runs"
rm -rf "$runs"
mkdir -p "$runs"
for scheme in ${schemes//,/ }; do
  for k in ${ks//,/ }; do
    dir="$runs/${scheme}_k$k"
    echo "validate.sh: $scheme scheme, k = $k"
    "$bin/windloads-validate" --write-span "$dir" --k "$k" --scheme "$scheme" --domain "$domain"
    WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" \
      --span "$dir/span.yaml" --out "$dir/rec" --no-plot | grep -E "^summary|^record|span.sh" || true
  done
done
"$bin/windloads-validate" --from-records "$runs" --csv "$csv" --plots "$out"
echo "table: $csv"
