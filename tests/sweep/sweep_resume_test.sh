#!/usr/bin/env bash
# Ctrl-C during a sweep, then the same command again: the interrupted sweep exits 130 and leaves
# its finished cases complete; the resumed one reruns only the unfinished cases (the finished
# ones' manifests are untouched) and ends with every case complete.
#
#   tests/sweep/sweep_resume_test.sh path/to/inhand source-dir
set -euo pipefail
bin="$(realpath "$1")"
src="$(realpath "$2")"
tmp="$(mktemp -d)"
pid=""
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sweep=("$bin" sweep "$src/scenarios/paper/hold_sphere.yaml" --grid object.mass=0.03,0.04,0.05,0.06
       --set duration=1.6 --set outputs.figures=false -j 1 --out "$tmp/s")
complete() { grep -ls '"status": "complete"' "$tmp"/s/cases/*/manifest.json 2>/dev/null | wc -l; }

"${sweep[@]}" > "$tmp/first.out" 2> "$tmp/first.err" &
pid=$!
for _ in $(seq 1200); do
  [ "$(complete)" -ge 1 ] && break
  kill -0 "$pid" 2>/dev/null || fail "sweep ended before the interrupt: $(cat "$tmp/first.err")"
  sleep 0.05
done
kill -INT "$pid"
set +e
wait "$pid"
rc=$?
set -e
pid=""
[ $rc -eq 130 ] || fail "interrupted sweep: exit $rc, want 130 ($(cat "$tmp/first.err"))"
done_before="$(complete)"
[ "$done_before" -ge 1 ] && [ "$done_before" -lt 4 ] || fail "$done_before cases complete after Ctrl-C"
pgrep -f "$tmp/s/cases" > /dev/null && fail "a worker outlived the interrupted sweep"
grep -q ',complete,' "$tmp/s/summary.csv" || fail "no summary after the interrupt"
md5sum $(grep -ls '"status": "complete"' "$tmp"/s/cases/*/manifest.json) > "$tmp/before.md5"

"${sweep[@]}" > "$tmp/second.out" 2> "$tmp/second.err" || fail "resumed sweep: $(cat "$tmp/second.err")"
grep -q "$done_before already complete, $((4 - done_before)) to run" "$tmp/second.err" ||
  fail "resume did not skip the finished cases: $(cat "$tmp/second.err")"
md5sum -c --quiet "$tmp/before.md5" || fail "a finished case was rerun"
[ "$(complete)" -eq 4 ] || fail "not every case complete after the resume"
echo "PASS: $done_before of 4 cases done at Ctrl-C; the resume ran the other $((4 - done_before))"
