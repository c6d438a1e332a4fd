# Sourced by bench.sh --realtime (which sets $here, $bin, $out, $domain, $seconds, $rt_args and
# ddsperf_rtt): fixed-rate runs, rate x sections, each with the recorder as span.sh starts it.
rt_span_of() {  # sections rate -> span file (bench.sh's span_of at a fixed rate)
  span_of "$1" 1000 "pacing: fixed_rate, rate_hz: $2, timeout_s: 10" rt
}
rt_run() {  # sections rate label [span.sh options] -> appends a row to realtime.csv, prints it
  local n=$1 rate=$2 label=$3
  shift 3
  rt_runs=$((rt_runs + 1))
  local k=$n ticks=$((rate * seconds)) log="$out/rt_${rt_runs}_${label}_${n}x${rate}"
  rm -rf "$log"
  WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" --span "$(rt_span_of "$n" "$rate")" --out "$log" \
    --no-plot --pacing fixed_rate --rate "$rate" --steps "$ticks" --sections-per-process "$k" \
    --latency-csv "$log.latency.csv" "${rt_args[@]}" "$@" >"$log.txt" 2>&1 || true
  local line
  line=$(grep '^realtime ' "$log.txt" || echo "")
  get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$line"; }
  local sent missed late p50 p99 p999 max missing
  sent=$(get loads_sent); missed=$(get missed_ticks); late=$(get late); missing=$(get missing)
  p50=$(get p50_us); p99=$(get p99_us); p999=$(get p999_us); max=$(get max_us)
  local pct
  pct=$(awk -v m="${missed:-nan}" -v t="$ticks" 'BEGIN { if (m == "nan" || m == "") print "nan"; else printf "%.2f", 100 * m / t }')
  local wake_motion wake_sections cpu_sections cpu_motion cpu_recorder wake_recorder
  cpu_motion=$(sed -n 's/^summary .* cpu_s=\([0-9.]*\).*/\1/p' "$log.txt" | awk -v t="$ticks" '{ printf "%.1f", 1e6 * $1 / t }')
  cpu_recorder=$(sed -n 's/^windloads-record: cpu_s=\([0-9.]*\).*/\1/p' "$log/logs/record.log" 2>/dev/null | awk -v t="$ticks" '{ printf "%.1f", 1e6 * $1 / t }')
  wake_recorder=$(sed -n 's/^windloads-record: .* wakeups=\([0-9]*\).*/\1/p' "$log/logs/record.log" 2>/dev/null | awk -v t="$ticks" '{ printf "%.2f", $1 / t }')
  wake_motion=$(sed -n 's/^summary .* wakeups=\([0-9]*\).*/\1/p' "$log.txt" | awk -v t="$ticks" '{ printf "%.2f", $1 / t }')
  wake_sections=$(grep -ho 'wakeups=[0-9]*' "$log"/logs/section_*.log 2>/dev/null | cut -d= -f2 | awk -v t="$ticks" '{ s += $1 } END { printf "%.2f", s / t }')
  cpu_sections=$(grep -ho 'cpu_s=[0-9.]*' "$log"/logs/section_*.log 2>/dev/null | cut -d= -f2 | awk -v t="$ticks" '{ s += $1 } END { printf "%.1f", 1e6 * s / t }')
  printf '%-13s %4s %5s %7s %6s %6s %8s %9s %9s %9s | %7s %7s %7s | %6s %6s %6s\n' "$label" "$n" "$rate" "$pct" "${late:-nan}" "${missing:-nan}" \
    "${p50:-nan}" "${p99:-nan}" "${p999:-nan}" "${max:-nan}" "$cpu_sections" "${cpu_motion:-nan}" "${cpu_recorder:-nan}" \
    "$wake_sections" "${wake_motion:-nan}" "${wake_recorder:-nan}"
  echo "$label,$n,$rate,$ticks,${sent:-nan},$pct,${late:-nan},${missing:-nan},${p50:-nan},${p99:-nan},${p999:-nan},${max:-nan},$cpu_sections,${cpu_motion:-nan},${cpu_recorder:-nan},$wake_sections,${wake_motion:-nan},${wake_recorder:-nan},$log.latency.csv" >>"$out/realtime.csv"
}

rt_runs=0
echo "label,sections,rate_hz,ticks,loads_sent,missed_pct,late,missing,p50_us,p99_us,p999_us,max_us,section_cpu_us_per_tick,motion_cpu_us_per_tick,recorder_cpu_us_per_tick,section_wakeups_per_tick,motion_wakeups_per_tick,recorder_wakeups_per_tick,latency_csv" >"$out/realtime.csv"
read -r dp50 dp99 <<<"$(ddsperf_rtt loopback)"
echo "bench.sh --realtime: $seconds s per point; loaded machine: compare rows of this run only"
echo "ddsperf ping/pong round trip (loopback, same run): p50 ${dp50} us, p99 ${dp99} us"
echo "(tick latency in us; then CPU in us per tick of the section processes, the motion node, the recorder; then their wakeups per tick)"
printf '%-13s %4s %5s %7s %6s %6s %8s %9s %9s %9s | %7s %7s %7s | %6s %6s %6s\n' mode sect rate missed% late miss p50 p99 p99.9 max cpu_sec cpu_mot cpu_rec wk_sec wk_mot wk_rec
for rate in 100 500 1000; do
  for n in 1 8 32; do
    rt_run "$n" "$rate" batched
  done
done
# The two wire layouts side by side, alternated (the machine's load drifts between runs).
for _ in 1 2; do
  rt_run 8 1000 per-section --per-section-types
  rt_run 8 1000 batched-again
done
read -r dp50b dp99b <<<"$(ddsperf_rtt loopback)"
echo "ddsperf ping/pong round trip again (after the runs): p50 ${dp50b} us, p99 ${dp99b} us"
echo "ddsperf,loopback,,,,,,,$dp50,$dp99,,,,,,,,," >>"$out/realtime.csv"

/usr/bin/python3 - "$out" <<'PY' || echo "bench.sh: plot failed" >&2
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = sys.argv[1]
rows = [r for r in csv.DictReader(open(os.path.join(d, "realtime.csv"))) if r["label"] in ("batched", "per-section")]
fig, axes = plt.subplots(1, 3, figsize=(14, 4), sharey=True)
for ax, rate in zip(axes, ("100", "500", "1000")):
    for r in rows:
        if r["rate_hz"] != rate or not os.path.exists(r["latency_csv"]):
            continue
        lat = [1e6 * float(l.split(",")[1]) for l in open(r["latency_csv"]).readlines()[1:]]
        if not lat:
            continue
        ax.hist(lat, bins=[10 * 1.12 ** k for k in range(90)], histtype="step", label=f'{r["label"]} {r["sections"]} sections')
    ax.axvline(1e6 / float(rate), color="grey", ls=":", label="tick period")
    ax.set_xscale("log"); ax.set_yscale("log"); ax.set_xlabel("tick latency [µs]"); ax.set_title(f"{rate} Hz")
    ax.grid(True, which="both", alpha=0.3); ax.legend(fontsize=7)
axes[0].set_ylabel("ticks")
fig.suptitle("windloads fixed-rate tick latency (UDP loopback, recorder running, loaded 2-core machine)")
fig.tight_layout(); fig.savefig(os.path.join(d, "realtime.png"), dpi=100)
print("plot:", os.path.join(d, "realtime.png"))
PY
echo "table: $out/realtime.csv"
echo "rt_missed_8x1k=$(awk -F, '$1 == "batched" && $2 == 8 && $3 == 1000 { print $6 }' "$out/realtime.csv")"
