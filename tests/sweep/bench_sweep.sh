#!/usr/bin/env bash
# Throughput of the local pool: the local controller's object matrix
# (scenarios/sweeps/local_object_matrix.yaml) run with -j 1 and then with -j 2 in this one
# invocation, each into a fresh folder; prints cases per second for both and their ratio.
# With --min-ratio R it fails when the ratio is below R (the acceptance is 1.8 on 2 cores).
# Other processes on the machine share the cores: note the load average printed with it.
#
#   tests/sweep/bench_sweep.sh path/to/inhand source-dir [--min-ratio 1.8] [--jobs 2]
set -euo pipefail
bin="$(realpath "$1")"
src="$(realpath "$2")"
shift 2
min=""
jobs=2
while [ $# -gt 0 ]; do
  case "$1" in
    --min-ratio) min="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
sweep="$src/scenarios/sweeps/local_object_matrix.yaml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

measure() {  # jobs -> seconds
  local t0 t1
  t0="$(date +%s.%N)"
  "$bin" sweep "$sweep" -j "$1" -q --out "$tmp/j$1" > /dev/null
  t1="$(date +%s.%N)"
  awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }'
}
"$bin" sweep "$sweep" --emit parallel --out "$tmp/plan" > /dev/null
cases="$(wc -l < "$tmp/plan/jobs.txt")"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
t1="$(measure 1)"
tj="$(measure "$jobs")"
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
ratio="$(awk -v a="$t1" -v b="$tj" 'BEGIN { print a / b }')"
printf 'sweep %s: %d cases\n' "$(basename "$sweep")" "$cases"
printf '  -j 1: %7.1f s  %.3f cases/s\n' "$t1" "$(awk -v n="$cases" -v t="$t1" 'BEGIN { print n / t }')"
printf '  -j %d: %7.1f s  %.3f cases/s\n' "$jobs" "$tj" "$(awk -v n="$cases" -v t="$tj" 'BEGIN { print n / t }')"
# pool occupancy: the cases' own wall time over the sweep's; about N when N workers stay busy,
# whatever else slows each case down (on a shared machine, a low ratio with occupancy near N
# means the cores were busy with other work, not that the pool idled)
occupancy() {  # jobs seconds
  cat "$tmp/j$1"/cases/*/manifest.json | awk -v t="$2" -F': ' '
    /"wall_seconds"/ { gsub(/[ ,]/, "", $2); s += $2 } END { printf "%.2f", s / t }'
}
printf '  pool occupancy (case wall time / sweep wall time): -j 1 %s, -j %d %s\n' \
  "$(occupancy 1 "$t1")" "$jobs" "$(occupancy "$jobs" "$tj")"
printf 'throughput ratio -j %d / -j 1: %.2f\n' "$jobs" "$ratio"
cmp "$tmp/j1/summary.csv" "$tmp/j$jobs/summary.csv" > /dev/null ||
  { echo "FAIL: -j 1 and -j $jobs summaries differ"; exit 1; }
if [ -n "$min" ] && awk -v r="$ratio" -v m="$min" 'BEGIN { exit !(r < m) }'; then
  echo "FAIL: ratio below $min"
  exit 1
fi
