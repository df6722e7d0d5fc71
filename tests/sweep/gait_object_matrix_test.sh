#!/usr/bin/env bash
# The gait object matrix of issue 10 (label `long`): runs scenarios/sweeps/gait_object_matrix.yaml
# (the rotate task, 2 pi about +x, on the one gait controller configuration; spheres of other
# radius, mass and friction, the ellipsoid, capsules along x and y, the paper's 9 cm cylinder
# over noise seeds 1-5) and asserts every row from its summary.csv (ground truth): outcome ok,
# not dropped, at least 2 pi about the commanded axis. Prints every row.
#   tests/sweep/gait_object_matrix_test.sh path/to/inhand SOURCE_DIR [-j N]
set -euo pipefail
. "$(dirname "$0")/matrix_lib.sh"
run_matrix gait_object_matrix "$@"
awk -F, "$rows_awk"'
  {
    about = num("rotation.about_axis_rad"); rate = num("rotation.rate_about_axis_rad_per_s")
    why = ""
    if ($col["outcome.status"] != "ok") why = why " " $col["outcome.status"]
    if (num("dropped") != 0) why = why " drop"
    if (about == "" || about < 2 * 3.14159265358979) why = why " angle"
    printf "%-28s %s  about x %s rad, rate %s rad/s, link contacts %s\n", $1,
           why == "" ? "ok" : "FAIL:" why, about, rate, $col["max_non_pad_contacts"]
    failed += why != ""
  }
  END { printf "%d of %d rows fail\n", failed, NR - 1; exit failed > 0 }
' "$csv"
