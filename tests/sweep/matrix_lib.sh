# Sourced by the matrix tests (object_matrix_test.sh, gait_object_matrix_test.sh).
# run_matrix NAME BIN SOURCE_DIR [sweep options]: runs the sweep scenarios/sweeps/NAME.yaml with
# the inhand binary BIN from source tree SOURCE_DIR into a temporary folder removed on exit, and
# sets csv to its summary.csv (exit 1 when the sweep wrote none). A dropped case exits 1: the
# rows say which. rows_awk: the awk prelude that names summary.csv's columns (col[name]) and
# reads a number (num(name), "" where blank or null).
rows_awk='
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  function num(name) { v = $col[name]; return (v == "" || v == "null") ? "" : v + 0 }'
run_matrix() {
  local name="$1" bin="$2" root="$3"
  shift 3
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  "$bin" sweep "$root/scenarios/sweeps/$name.yaml" -q --out "$tmp/m" -j 2 "$@" >/dev/null || true
  csv="$tmp/m/summary.csv"
  [ -f "$csv" ] || { echo "the sweep wrote no summary.csv" >&2; exit 1; }
}
