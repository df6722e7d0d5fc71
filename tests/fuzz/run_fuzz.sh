#!/usr/bin/env bash
# run_fuzz.sh FUZZER SOURCE_DIR SECONDS: a bounded libFuzzer run of the scenario loader, seeded
# with the repository's scenarios, the bad-input files and the regression corpus. New corpus
# entries go to a scratch folder; a crashing input is written to ./crash-* (ctest's working
# folder): copy it into tests/fuzz/regressions/ so that every test run replays it.
set -u
fuzzer="$1"; src="$2"; secs="$3"
corpus="$(mktemp -d)"; trap 'rm -rf "$corpus"' EXIT
"$fuzzer" -max_total_time="$secs" -dict="$src/tests/fuzz/scenario.dict" -max_len=16384 \
  -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$PWD/" \
  "$corpus" "$src/tests/fuzz/regressions" "$src/scenarios/paper" "$src/scenarios/common" \
  "$src/tests/workbench/data"
