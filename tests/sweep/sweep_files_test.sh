#!/usr/bin/env bash
# Every sweep file under scenarios/sweeps/ expands and every one of its cases loads (the sweep
# validates them all before writing its job list): the README's tables stay reproducible.
#
#   tests/sweep/sweep_files_test.sh path/to/inhand source-dir
set -euo pipefail
bin="$(realpath "$1")"
src="$(realpath "$2")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
n=0
for f in "$src"/scenarios/sweeps/*.yaml; do
  name="$(basename "$f" .yaml)"
  "$bin" sweep "$f" --emit parallel --out "$tmp/$name" > /dev/null ||
    { echo "FAIL: $f does not expand"; exit 1; }
  echo "$name: $(wc -l < "$tmp/$name/jobs.txt") cases"
  n=$((n + 1))
done
[ "$n" -ge 3 ] || { echo "FAIL: expected the local and the two gait sweep files"; exit 1; }
[ "$(wc -l < "$tmp/local_object_matrix/jobs.txt")" -eq 31 ] || { echo "FAIL: local matrix size"; exit 1; }
[ "$(wc -l < "$tmp/gait_seed_matrix/jobs.txt")" -eq 7 ] || { echo "FAIL: gait matrix size"; exit 1; }
[ "$(wc -l < "$tmp/gait_axis_matrix/jobs.txt")" -eq 35 ] || { echo "FAIL: gait axis matrix size"; exit 1; }
grep -q "axis-+x_seed-1" "$tmp/gait_axis_matrix/sweep.json" || { echo "FAIL: axis labels"; exit 1; }
echo PASS
