#!/usr/bin/env bash
# Soak: 8 sections (the default span) in lock-step for 10^6 steps at the highest rate, recorded.
# Checks zero lost or duplicated samples (the recorder's summary) and reports the resident memory
# of every node after warm-up and at the end.  Not part of CI; takes about 15 minutes here.
#
# Usage: launch_scripts/soak.sh [--steps N] [--out DIR] [--domain N]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
steps=1000000
out=""
domain=80
while (($#)); do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    -h|--help) windloads_help 7; exit 0 ;;
    *) echo "soak.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
windloads_prepare
out="${out:-$out_root/soak}"
mkdir -p "$out"
rss() {  # resident memory [kB] of every windloads process of this domain's run
  for p in $(pgrep -f "windloads-(section|motion|record) --span" || true); do
    r=$(awk '/VmRSS/ {print $2}' /proc/"$p"/status 2>/dev/null || true)
    [[ -n "$r" ]] && printf '%s (pid %s) %s kB\n' "$(tr '\0' ' ' </proc/"$p"/cmdline | awk '{print $1}' | xargs basename)" "$p" "$r"
  done
}
WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" --steps "$steps" --domain "$domain" --out "$out/run" --no-plot \
  >"$out/span.log" 2>&1 &
run=$!
trap 'kill -TERM $run 2>/dev/null; wait $run 2>/dev/null' INT TERM
for _ in $(seq 600); do grep -q "windloads-motion: step" "$out/span.log" 2>/dev/null && break; kill -0 "$run" 2>/dev/null || break; sleep 1; done
echo "resident memory after warm-up:" | tee "$out/rss.txt"
rss | sort | tee -a "$out/rss.txt"
last=""
while kill -0 "$run" 2>/dev/null; do
  now=$(rss | sort || true)
  [[ -n "$now" ]] && last="$now"
  sleep 5
done
wait "$run" || true
echo "resident memory near the end:" | tee -a "$out/rss.txt"
echo "$last" | tee -a "$out/rss.txt"
grep -E "^summary|record (complete|INCOMPLETE)|^ +[0-9]+ +[0-9]+" "$out/span.log" | tee "$out/summary.txt"
grep -q "record complete" "$out/span.log"
