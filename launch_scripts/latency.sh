#!/usr/bin/env bash
# Round-trip latency of the lock-step loop (motion -> section -> load -> motion source) for 1 and
# 8 sections, beside Cyclone's own ddsperf ping/pong between two processes on the same DDS config.
# Prints a table; the last line is ratio_p50=<our 1-section p50 / raw DDS p50>.
#
# Usage: launch_scripts/latency.sh [--steps N] [--domain N] [--dds-config FILE] [--out DIR]
#   --steps N          lock-step steps per run (default 20000)
#   --domain N         DDS domain id of our runs; ddsperf uses N+1 (default 40)
#   --dds-config FILE  Cyclone DDS XML (default config/dds/loopback.xml)
#   --out DIR          work folder (default out/latency)
# ddsperf reports half the round trip; the table doubles it so both columns are round trips.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
steps=20000
domain=40
dds_config="$here/config/dds/loopback.xml"
out=""
while (($#)); do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --dds-config) dds_config="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) windloads_help 11; exit 0 ;;
    *) echo "latency.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
windloads_prepare
out="${out:-$out_root/latency}"
mkdir -p "$out"
export CYCLONEDDS_URI="file://$dds_config"

pong_pid=""
cleanup() { [[ -n "$pong_pid" ]] && kill "$pong_pid" 2>/dev/null; wait 2>/dev/null || true; }
trap cleanup EXIT
trap 'cleanup; exit 130' INT TERM

# Raw DDS: ddsperf ping/pong (waitset triggering, like our nodes), 12-byte samples, 10 s.
raw_domain=$((domain + 1))
ddsperf -i "$raw_domain" -D 14 pong waitset >"$out/ddsperf_pong.log" 2>&1 &
pong_pid=$!
ddsperf -i "$raw_domain" -D 12 ping waitset >"$out/ddsperf_ping.log" 2>&1 || true
kill "$pong_pid" 2>/dev/null || true
wait "$pong_pid" 2>/dev/null || true
pong_pid=""
# Median over the per-second reports (skipping the first two: discovery, warm-up) of 50% and 99%.
per_second() {  # column name -> one value per report line
  awk -v want="$1" '/ size [0-9]+ mean/ { if ($2 + 0 < 3) next
    for (i = 1; i <= NF; i++) if ($i == want) { v = $(i+1); sub(/us$/, "", v); print v + 0 } }' "$out/ddsperf_ping.log"
}
median_x2() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else printf "%.1f\n", 2 * v[int((NR + 1) / 2)] }'; }
raw_p50=$(per_second "50%" | median_x2)
raw_p99=$(per_second "99%" | median_x2)

run_span() {  # sections -> prints the motion node's summary line
  local n=$1 span="$out/latency_$1.yaml"
  {
    echo "name: latency_$n"
    echo "dds: {domain_id: $domain}"
    echo "time_step: 0.01"
    echo "steps: $steps"
    echo "motion: {kind: harmonic, dof: alpha, amplitude: 0.02, frequency_hz: 0.2, ramp_periods: 1, pacing: lock_step, timeout_s: 10}"
    echo "sections:"
    for i in $(seq "$n"); do
      echo "  - {id: $i, y: $((100 * i)), deck: $here/config/decks/akashi.yaml, influence_length: 100, mean_wind_speed: 40}"
    done
  } >"$span"
  WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" --span "$span" --out "$out/run_$n" \
    --dds-config "$dds_config" --no-plot | grep '^summary'
}
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }
one=$(run_span 1)
eight=$(run_span 8)

printf '%-34s %12s %12s %14s\n' "round trip, lock-step" "p50 [us]" "p99 [us]" "steps/s"
printf '%-34s %12s %12s %14s\n' "raw DDS (ddsperf ping/pong x2)" "$raw_p50" "$raw_p99" "-"
printf '%-34s %12s %12s %14s\n' "windloads, 1 section" "$(field rtt_p50_us "$one")" "$(field rtt_p99_us "$one")" "$(field steps_per_s "$one")"
printf '%-34s %12s %12s %14s\n' "windloads, 8 sections" "$(field rtt_p50_us "$eight")" "$(field rtt_p99_us "$eight")" "$(field steps_per_s "$eight")"
awk -v ours="$(field rtt_p50_us "$one")" -v raw="$raw_p50" 'BEGIN { printf "ratio_p50=%.2f\n", ours / raw }'
