#!/usr/bin/env bash
# Buffeting response of a modal span two ways: the frequency-domain analysis (windloads-buffeting)
# and long time-domain runs over DDS (section nodes, the gust node streaming the turbulence,
# windloads-solver as the time master with implicit coupling), several seeds per case, compared:
# RMS with 95% intervals (batch means), Welch PSDs, resonance peaks, observed 10-minute peaks.
# Cases: each speed factor of the frequency-domain flutter speed, with the self-excited loads and
# without them (model: {self_excited: false}). Prints one table per case and a summary; the last
# line is rms_ratio_worst=<the time/frequency RMS ratio furthest from 1 among the checked
# quantities (modal coordinates, mid-span h and alpha) whose 95% interval is narrower than +-3%>.
#
# Usage: launch_scripts/buffeting.sh [--span FILE] [--structure FILE] [--wind NAME|FILE]
#                                    [--factors LIST] [--seeds N] [--seeds-off N] [--seconds S]
#                                    [--time-step DT] [--interpolation linear|quadratic]
#                                    [--out DIR] [--domain N] [--no-off]
#   --span FILE        span (default config/spans/akashi_8_turbulent.yaml: 8 Akashi sections)
#   --structure FILE   its modes (default config/structures/akashi_span_modes.yaml)
#   --wind NAME|FILE   wind config (default open_terrain); its time step is set to --time-step
#   --factors LIST     mean speeds as fractions of the flutter speed (default 0.5,0.8)
#   --seeds N          records per case with the self-excited loads (default 9)
#   --seeds-off N      records per case without them (default 2)
#   --seconds S        simulated seconds per record (default 16000)
#   --time-step DT     of the solver and of the wind (default 0.2 s: 30 steps per torsion period)
#   --interpolation I  the sections' input between samples (default linear: the gust is
#                      synthesised up to the Nyquist frequency of DT, where a parabola through
#                      three samples overshoots the band-limited signal; with Akashi's fast lift
#                      lag that made the lift RMS 10% high at dt 0.2 s; docs/guide/buffeting.md)
#   --out DIR          (default out/buffeting)
#   --domain N         DDS domain id (default 0)
#   --no-off           skip the cases without self-excited loads
#   --bench N          instead: the benchmark span of windloads-bench (N Akashi sections along
#                      1991 m, 6 modes, U = 26 m/s, dt 0.2 s): the frequency-domain analysis's
#                      wall time (4096 frequencies) and a 600-s record over DDS, simulated
#                      seconds per wall second
# Exit status: 0 when every applicable check passed, 1 when one failed, 2 on bad options.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck source=launch_scripts/lib.sh
source "$here/launch_scripts/lib.sh"
span_file="$here/config/spans/akashi_8_turbulent.yaml"
structure="$here/config/structures/akashi_span_modes.yaml"
wind=open_terrain
factors="0.5,0.8"
seeds=9
seeds_off=2
seconds=16000
dt=0.2
interpolation=linear
out=""
domain=0
off=1
bench=""
while (($#)); do
  case "$1" in
    --span) span_file="$2"; shift 2 ;;
    --structure) structure="$2"; shift 2 ;;
    --wind) wind="$2"; shift 2 ;;
    --factors) factors="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --seeds-off) seeds_off="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --time-step) dt="$2"; shift 2 ;;
    --interpolation) interpolation="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --no-off) off=0; shift ;;
    --bench) bench="$2"; shift 2 ;;
    -h|--help) windloads_help 28; exit 0 ;;
    *) echo "buffeting.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$interpolation" == linear || "$interpolation" == quadratic ]] ||
  { echo "buffeting.sh: --interpolation: expected linear or quadratic, got '$interpolation'" >&2; exit 2; }
for n in "$seeds" "$seeds_off"; do
  [[ "$n" =~ ^[0-9]+$ ]] || { echo "buffeting.sh: --seeds, --seeds-off: expected a whole number" >&2; exit 2; }
done
windloads_prepare
out="${out:-$out_root/buffeting}"
mkdir -p "$out"
span_file="$(cd "$(dirname "$span_file")" && pwd)/$(basename "$span_file")"
structure="$(cd "$(dirname "$structure")" && pwd)/$(basename "$structure")"
wind_file="$wind"
[[ -f "$wind_file" ]] || wind_file="$here/config/wind/$wind.yaml"
[[ -f "$wind_file" ]] || { echo "buffeting.sh: no wind config $wind_file" >&2; exit 2; }

if [[ -n "$bench" ]]; then
  [[ "$bench" =~ ^[1-9][0-9]*$ ]] || { echo "buffeting.sh: --bench: expected a number of sections" >&2; exit 2; }
  dir="$out/bench_$bench"
  mkdir -p "$dir"
  # The span and modes of windloads-bench's BM_Buffeting* (bench_main.cpp: buffeting_span).
  /usr/bin/python3 - "$dir" "$bench" "$here" "$domain" "$wind_file" <<'PY'
import math, os, re, sys
d, n, here, domain, wind = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
length, U = 1991.0, 26.0
l = length / n
ys = [-0.5 * length + (i + 0.5) * l for i in range(n)]
with open(os.path.join(d, "span.yaml"), "w") as f:
    f.write("name: bench_%d\ndds: {domain_id: %s}\ntime_step: 0.2\nsteps: 3000\n" % (n, domain))
    f.write("gust: {source: dds, wind: %s}\nmodel: {initial_history: steady}\n" % os.path.join(d, "wind.yaml"))
    f.write("motion: {kind: harmonic, amplitude: 0, frequency_hz: 1, timeout_s: 60}\nsections:\n")
    for i, y in enumerate(ys):
        f.write("  - {id: %d, y: %r, deck: %s, influence_length: %r, mean_wind_speed: %r}\n" % (i + 1, y, os.path.join(here, "config", "decks", "akashi.yaml"), l, U))
grid = [-0.5 * length + length * k / 64 for k in range(65)]
with open(os.path.join(d, "modes.yaml"), "w") as f:
    f.write("name: bench modes\nmass: 23000.0\ninertia: 3.312e6\nmodes:\n")
    for j, fr in enumerate([0.064, 0.086, 0.13, 0.15, 0.23, 0.33]):
        torsion = j >= 3
        h = (j - 2) if torsion else (j + 1)
        shape = [math.sin(h * math.pi * (y / length + 0.5)) for y in grid]
        f.write("  - name: mode %d\n    frequency_hz: %r\n    damping: 0.005\n    shape:\n      y: %r\n      %s: %r\n" % (j + 1, fr, grid, "pitch" if torsion else "heave", shape))
w = open(wind).read()
w = re.sub(r"(?m)^time_step:.*$", "time_step: 0.2", w)
w = re.sub(r"(?m)^lead_time:.*$", "lead_time: 2", w)
w = re.sub(r"(?m)^duration:.*$", "", w) + "duration: 700\n"
open(os.path.join(d, "wind.yaml"), "w").write(w)
PY
  start=$(date +%s.%N)
  "$bin/windloads-buffeting" --span "$dir/span.yaml" --structure "$dir/modes.yaml" --frequencies 4096 --no-plot >"$dir/frequency_domain.txt"
  fd=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
  WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" --span "$dir/span.yaml" --out "$dir/run" \
    --sections-per-process 8 --solver "--structure $dir/modes.yaml --coupling implicit --initial-modes 0,0,0,0,0,0 --out $dir/record.csv" \
    | grep "windloads-solver:" | tee "$dir/time_domain.txt"
  wall=$(sed -n 's/.*, \([0-9.]*\) s$/\1/p' "$dir/time_domain.txt")
  echo "frequency domain, $bench sections x 6 modes x 4096 frequencies: $fd s (with loading the configs)"
  echo "time domain over DDS, $bench sections, dt 0.2 s: 600 s simulated in $wall s: $(awk -v w="$wall" 'BEGIN { printf "%.1f", 600 / w }') simulated s per wall s"
  exit 0
fi

"$bin/windloads-flutter" --span "$span_file" --structure "$structure" --speed-min 5 --speed-max 400 --table 0 | tee "$out/flutter.txt"
uf=$(sed -n 's/^flutter_speed=//p' "$out/flutter.txt")
[[ -n "$uf" ]] || { echo "buffeting.sh: no flutter speed in the frequency domain" >&2; exit 1; }
steps=$(awk -v s="$seconds" -v dt="$dt" 'BEGIN { printf "%d", s / dt + 0.5 }')

# Writes CASE/span_SEED.yaml and CASE/wind_SEED.yaml: the span with every speed scaled so that the
# first section's is U, the time step and steps, the domain, the gust node, the held start, the
# interpolation, self_excited.
write_case() {  # dir U seed self_excited
  /usr/bin/python3 - "$span_file" "$wind_file" "$1" "$2" "$3" "$4" "$dt" "$steps" "$domain" "$interpolation" <<'PY'
import os, re, sys
span, wind, case, U, seed, se, dt, steps, domain, interpolation = sys.argv[1:]
text = open(span).read()
speeds = [float(x) for x in re.findall(r"mean_wind_speed:\s*([0-9.eE+-]+)", text)]
scale = float(U) / speeds[0]
text = re.sub(r"(mean_wind_speed:\s*)([0-9.eE+-]+)", lambda m: m.group(1) + repr(float(m.group(2)) * scale), text)
text = re.sub(r"(?m)^time_step:.*$", "time_step: " + dt, text)
text = re.sub(r"(?m)^steps:.*$", "steps: " + steps, text)
text = re.sub(r"(?m)^  domain_id:.*$", "  domain_id: " + domain, text)
here = os.path.dirname(span)
text = re.sub(r"deck: ([a-z_0-9]+)([,}])", lambda m: "deck: " + os.path.join(here, "..", "decks", m.group(1) + ".yaml") + m.group(2), text)
w = os.path.join(case, "wind_%s.yaml" % seed)
text = re.sub(r"(?m)^  wind:.*$", "  wind: " + w, text)
if "gust:" not in text:
    text += "gust: {source: dds, wind: %s}\n" % w
if re.search(r"(?m)^model:[ \t]*\S", text):
    sys.exit("buffeting.sh: %s: write its model: settings as a block (one key a line), not inline" % span)
if not re.search(r"(?m)^model:[ \t]*\n", text):
    text += "model:\n"
text = re.sub(r"(?m)^  (initial_history|interpolation):.*\n", "", text)
text = re.sub(r"(?m)^model:\n", "model:\n  initial_history: steady\n  interpolation: %s\n" % interpolation, text)
if se == "false":
    text = re.sub(r"(?m)^model:\n", "model:\n  self_excited: false\n", text)
open(os.path.join(case, "span_%s.yaml" % seed), "w").write(text)
wtext = open(wind).read()
wtext = re.sub(r"(?m)^time_step:.*$", "time_step: " + dt, wtext)
wtext = re.sub(r"(?m)^seed:.*$", "seed: %d" % (1000 + int(seed)), wtext)
wtext = re.sub(r"(?m)^lead_time:.*$", "lead_time: %g" % (10 * float(dt)), wtext)
# the gust node stops at the wind's duration: past the solver's last step
wtext = re.sub(r"(?m)^duration:.*$", "", wtext) + "duration: %g\n" % ((int(steps) + 100) * float(dt))
open(w, "w").write(wtext)
PY
}

status=0
summary="$out/summary.txt"
: >"$summary"
for f in ${factors//,/ }; do
  U=$(awk -v f="$f" -v u="$uf" 'BEGIN { printf "%.4f", f * u }')
  for se in true false; do
    [[ "$se" == false && "$off" == 0 ]] && continue
    n=$seeds
    [[ "$se" == false ]] && n=$seeds_off
    ((n > 0)) || continue
    name="U_${U}_self_excited_${se}"
    case_dir="$out/$name"
    mkdir -p "$case_dir"
    echo "== $name: U = $U m/s (${f} x U_f = $uf m/s), self-excited loads $se, $n records of $seconds s, dt $dt s"
    records=()
    for ((seed = 1; seed <= n; seed++)); do
      write_case "$case_dir" "$U" "$seed" "$se"
      record="$case_dir/record_$seed.csv"
      if [[ -s "$record" ]] && [[ $(($(wc -l <"$record") - 2)) -ge "$steps" ]]; then
        echo "   record $seed/$n: kept ($record)"
      else
        start=$(date +%s)
        WINDLOADS_SKIP_SETUP=1 WINDLOADS_BIN="$bin" "$here/launch_scripts/span.sh" --span "$case_dir/span_$seed.yaml" \
          --out "$case_dir/run_$seed" --sections-per-process 8 \
          --solver "--structure $structure --coupling implicit --initial-modes $(awk -v n="$(grep -c '^  - name:' "$structure")" 'BEGIN { for (i = 1; i <= n; i++) printf "%s0", (i > 1 ? "," : "") }') --out $record.part" \
          | grep "windloads-solver:" || true
        if [[ ! -s "$record.part" ]] || [[ $(($(wc -l <"$record.part") - 2)) -lt "$steps" ]]; then
          echo "buffeting.sh: record $seed of $name is incomplete (see $case_dir/run_$seed/logs)" >&2
          exit 1
        fi
        mv "$record.part" "$record"
        echo "   record $seed/$n: $seconds s simulated in $(($(date +%s) - start)) s"
      fi
      records+=("$record")
    done
    list=$(IFS=,; echo "${records[*]}")
    case_status=0
    "$bin/windloads-buffeting" --span "$case_dir/span_1.yaml" --structure "$structure" --records "$list" --out "$case_dir" \
      | tee "$case_dir/comparison.txt" || case_status=$?
    ((case_status == 0)) || status=1
    {
      echo "$name (U/U_f = $f)"
      sed -n '/^quantity .*RMS FD/,/^$/p' "$case_dir/comparison.txt" | grep -E "^(quantity|q_|h_mid|alpha_mid)" || true
      grep "^rms_ratio_worst=" "$case_dir/comparison.txt" | sed 's/^/  case /' || true
      echo
    } >>"$summary"
  done
done
echo
echo "== summary (every case; tables in $out/*/comparison.txt, plots $out/*/buffeting_*.png)"
cat "$summary"
# The worst ratio among the checked quantities whose interval is narrower than +-3%, every case.
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, os, sys
worst, worst_all = 1.0, 1.0
for path in sorted(glob.glob(os.path.join(sys.argv[1], "*", "comparison.csv"))):
    for r in csv.DictReader(open(path)):
        if r["checked"] != "1":
            continue
        ratio = float(r["ratio"])
        if abs(ratio - 1) > abs(worst_all - 1):
            worst_all = ratio
        if float(r["rms_half_width_95"]) < 0.03 * float(r["rms_time_domain"]) and abs(ratio - 1) > abs(worst - 1):
            worst = ratio
print("rms_ratio_worst_all=%.4f" % worst_all)
print("rms_ratio_worst=%.4f" % worst)
PY
exit "$status"
