#!/usr/bin/env bash
# run_fuzz.sh FUZZER SOURCE_DIR SECONDS [SEED]: a bounded libFuzzer run of the scenario loader,
# seeded with the repository's scenarios, the bad-input files and the regression corpus.
# SEED fixes libFuzzer's random stream: the same inputs in the same order, up to where the time
# runs out. CI's 45 s run passes one, so that its result does not depend on a draw. Without it
# (the 10-minute run) libFuzzer draws one and prints it ("Seed: N"); pass N to replay a finding.
# New corpus entries go to a scratch folder; a crashing input is written to ./crash-* (ctest's
# working folder): copy it into tests/fuzz/regressions/ so that every test run replays it.
set -u
fuzzer="$1"; src="$2"; secs="$3"; seed="${4:-0}"
corpus="$(mktemp -d)"; trap 'rm -rf "$corpus"' EXIT
"$fuzzer" -max_total_time="$secs" -seed="$seed" -dict="$src/tests/fuzz/scenario.dict" -max_len=16384 \
  -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$PWD/" \
  "$corpus" "$src/tests/fuzz/regressions" "$src/scenarios/paper" "$src/scenarios/common" \
  "$src/tests/workbench/data"
