#!/usr/bin/env bash
# `inhand sweep` as a user types it: the command-line grid, case folders named from their
# overrides, the summary's rows and aggregates, a resumed sweep that runs nothing, bad input
# (exit 2, file:line), the emitted Slurm script, and a GNU parallel job list whose collected
# summary is byte-identical to the local pool's.
#
#   tests/sweep/sweep_cli_test.sh path/to/inhand source-dir
set -euo pipefail
bin="$(realpath "$1")"
src="$(realpath "$2")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scenario="$src/scenarios/paper/hold_sphere.yaml"
common=(--set duration=1.6 --set outputs.figures=false)

# the local pool: 2 masses x 2 seeds
"$bin" sweep "$scenario" --grid object.mass=0.03,0.06 --seeds 1-2 "${common[@]}" -j 2 \
  --out "$tmp/pool" > "$tmp/pool.out" 2> "$tmp/pool.err" || fail "pool run: $(cat "$tmp/pool.err")"
for c in mass-0.03_seed-1 mass-0.03_seed-2 mass-0.06_seed-1 mass-0.06_seed-2; do
  grep -qs '"status": "complete"' "$tmp/pool/cases/$c/manifest.json" || fail "case $c not complete"
done
grep -qE "mass: 0\.0(6|59999)" "$tmp/pool/cases/mass-0.06_seed-2/scenario.resolved.yaml" || fail "mass override"
grep -q "^seed: 2" "$tmp/pool/cases/mass-0.06_seed-2/scenario.resolved.yaml" || fail "seed override"
[ "$(wc -l < "$tmp/pool/summary.csv")" -eq 5 ] || fail "summary.csv: header + 4 rows expected"
head -1 "$tmp/pool/summary.csv" | grep -q '^case,object.mass,seed,status,outcome,' || fail "csv header"
grep -q '^mass-0.06_seed-2,0.06,2,complete,ok,' "$tmp/pool/summary.csv" || fail "csv row"
grep -q '^## by object.mass' "$tmp/pool/summary.md" || fail "no aggregate per mass"
grep -q '^| 0.03 | 2 | 2 | 0 | 0 | 0 | 0.00 |' "$tmp/pool/summary.md" || fail "mass aggregate row"
grep -q 'class="ok"' "$tmp/pool/report.html" || fail "report rows not coloured"
grep -q 'data:image/png;base64,' "$tmp/pool/report.html" || fail "report without embedded plots"
if grep -qE 'src="https?:|href="https?:' "$tmp/pool/report.html"; then fail "report uses the network"; fi

# resume: everything is complete, nothing runs, no manifest changes
md5sum "$tmp"/pool/cases/*/manifest.json > "$tmp/before.md5"
"$bin" sweep "$scenario" --grid object.mass=0.03,0.06 --seeds 1-2 "${common[@]}" -j 2 \
  --out "$tmp/pool" > /dev/null 2> "$tmp/resume.err"
grep -q '4 already complete, 0 to run' "$tmp/resume.err" || fail "resume: $(cat "$tmp/resume.err")"
md5sum -c --quiet "$tmp/before.md5" || fail "resume reran a complete case"

# bad input: exit 2 with where and what
set +e
"$bin" sweep "$scenario" --grid object.mass=0.03,-1 --out "$tmp/bad" > /dev/null 2> "$tmp/bad.err"
rc=$?
set -e
[ $rc -eq 2 ] || fail "bad grid value: exit $rc, want 2"
grep -q 'object.mass' "$tmp/bad.err" || fail "bad grid value message: $(cat "$tmp/bad.err")"
[ ! -e "$tmp/bad/cases" ] || fail "bad input started cases"
mkdir -p "$tmp/sw" && printf 'scenario: %s\ngrid:\n  object.mass: 0.1\nseeds: 1-2\n' "$scenario" \
  > "$tmp/sw/bad.yaml"
set +e
"$bin" sweep "$tmp/sw/bad.yaml" --out "$tmp/bad2" > /dev/null 2> "$tmp/bad2.err"
rc=$?
set -e
[ $rc -eq 2 ] || fail "bad sweep file: exit $rc"
grep -q "bad.yaml:3: grid.object.mass: must be a non-empty list" "$tmp/bad2.err" ||
  fail "bad sweep file message: $(cat "$tmp/bad2.err")"
printf 'scenario: %s\nseeds: 1\nbogus: 1\n' "$scenario" > "$tmp/sw/unknown.yaml"
set +e
"$bin" sweep "$tmp/sw/unknown.yaml" --out "$tmp/bad3" > /dev/null 2> "$tmp/bad3.err"
rc=$?
set -e
[ $rc -eq 2 ] && grep -q "unknown.yaml:3: bogus: unknown key" "$tmp/bad3.err" ||
  fail "unknown key: rc $rc: $(cat "$tmp/bad3.err")"

# --emit slurm: a job array with %K, one inhand run per task, nothing run
"$bin" sweep "$scenario" --grid object.mass=0.03,0.06 --seeds 1-2 "${common[@]}" -j 3 \
  --out "$tmp/slurm" --emit slurm > /dev/null
s="$tmp/slurm/sweep.sbatch"
grep -q '^#SBATCH --array=0-3%3$' "$s" || fail "no job array line"
grep -q 'SLURM_ARRAY_TASK_ID' "$s" || fail "task id unused"
[ "$(grep -c '"$inhand" run ' "$s")" -eq 4 ] || fail "one inhand run per case expected"
bash -n "$s" || fail "sbatch script does not parse"
[ -z "$(ls "$tmp/slurm/cases")" ] || fail "emit ran cases"

# --emit parallel, run by GNU parallel, then --collect: the same summary as the pool's
"$bin" sweep "$scenario" --grid object.mass=0.03,0.06 --seeds 1-2 "${common[@]}" \
  --out "$tmp/par" --emit parallel > /dev/null
[ "$(wc -l < "$tmp/par/jobs.txt")" -eq 4 ] || fail "jobs.txt: 4 lines expected"
if command -v parallel > /dev/null; then
  parallel --will-cite -j 2 < "$tmp/par/jobs.txt" || fail "parallel failed"
else
  echo "note: GNU parallel not installed; running the job list with bash"
  bash "$tmp/par/jobs.txt"
fi
"$bin" sweep --collect "$tmp/par" > /dev/null || fail "collect"
cmp "$tmp/pool/summary.csv" "$tmp/par/summary.csv" || fail "summary.csv differs from the pool's"
cmp "$tmp/pool/summary.md" "$tmp/par/summary.md" || fail "summary.md differs from the pool's"
echo "PASS"
