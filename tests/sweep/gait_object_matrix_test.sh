#!/usr/bin/env bash
# The gait object matrix of issue 10 (label `long`): runs scenarios/sweeps/gait_object_matrix.yaml
# (the rotate task, 2 pi about +x, on the one gait controller configuration; spheres of other
# radius, mass and friction, the ellipsoid, capsules along x and y, the paper's 9 cm cylinder
# over noise seeds 1-5) and asserts every row from its summary.csv (ground truth): outcome ok,
# not dropped, at least 2 pi about the commanded axis. Prints every row.
#   tests/sweep/gait_object_matrix_test.sh path/to/inhand SOURCE_DIR [-j N]
set -euo pipefail
bin="$1"
root="$2"
shift 2
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bin" sweep "$root/scenarios/sweeps/gait_object_matrix.yaml" -q --out "$tmp/m" -j 2 "$@" \
  >/dev/null || true  # a dropped case exits 1: the rows below say which
csv="$tmp/m/summary.csv"
[ -f "$csv" ] || { echo "the sweep wrote no summary.csv" >&2; exit 1; }
awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  function num(name) { v = $col[name]; return (v == "" || v == "null") ? "" : v + 0 }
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
