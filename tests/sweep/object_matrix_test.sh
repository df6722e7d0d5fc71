#!/usr/bin/env bash
# The object matrix of issue 9 (label `long`): runs scenarios/sweeps/local_object_matrix.yaml
# and asserts every row from its summary.csv (ground truth): outcome ok; orientation RMS
# <= 0.02 rad noise-free, <= 0.03 rad with vision noise; final error <= 0.01 rad noise-free;
# the worst finger's grip-force RMS error <= 20 % of its desired force. Prints every row.
#   tests/sweep/object_matrix_test.sh path/to/inhand SOURCE_DIR [-j N]
# OBJECT_MATRIX=NAME: another sweep of the same task (scenarios/sweeps/NAME.yaml), same rows.
# KNOWN_OUT=ERE: rows whose case name matches are printed ("known out", or "now in" once they
# pass) but do not fail the test: for a matrix beyond issue 9's (local_axis_matrix,
# local_box_matrix), whose out-of-bounds rows are stated in docs/robustness.md. Issue 9's own
# matrix never sets it.
set -euo pipefail
. "$(dirname "$0")/matrix_lib.sh"
run_matrix "${OBJECT_MATRIX:-local_object_matrix}" "$@"
awk -F, -v known="${KNOWN_OUT:-}" "$rows_awk"'
  {
    noisy = col["noise"] && $col["noise"] != ""
    rms = num("orientation.rms_error_rad"); fin = num("orientation.final_error_rad")
    grip = num("fingers.worst.grip_force_rms_error_rel")
    why = ""
    if ($col["outcome.status"] != "ok") why = why " " $col["outcome.status"]
    if (rms == "" || rms > (noisy ? 0.03 : 0.02)) why = why " rms"
    if (!noisy && (fin == "" || fin > 0.01)) why = why " final"
    if (grip == "" || grip > 0.2) why = why " grip"
    listed = known != "" && $1 ~ known
    verdict = why == "" ? (listed ? "now in (listed in KNOWN_OUT)" : "ok") \
                        : (listed ? "known out:" why : "FAIL:" why)
    printf "%-34s %s  rms %s final %s grip %s\n", $1, verdict, rms, fin, grip
    failed += why != "" && !listed
    out += why != "" && listed
  }
  END {
    printf "%d of %d rows fail", failed, NR - 1
    if (known != "") printf ", %d known out", out
    printf "\n"
    exit failed > 0
  }
' "$csv"
