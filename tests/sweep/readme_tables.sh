#!/usr/bin/env bash
# Regenerates the robustness tables of docs/robustness.md from the committed sweep files: every block
#   <!-- sweep-table: NAME -->
#   ...
#   <!-- /sweep-table -->
# in docs/robustness.md is replaced by the summary.md of `inhand sweep scenarios/sweeps/NAME.yaml`, run
# afresh into a temporary folder (never resumed from an older build's cases), less its title.
#
#   tests/sweep/readme_tables.sh [path/to/inhand] [-j N]      (from the repository root)
#   READ_FROM=DIR tests/sweep/readme_tables.sh   splices DIR/NAME/summary.md of sweeps already run
#                                                (NAME/ missing there: that sweep is run here)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build/default/app/inhand}"
shift || true
jobs=("$@")
readme="$root/docs/robustness.md"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
names=$(sed -n 's/^<!-- sweep-table: \([A-Za-z0-9_]*\) -->$/\1/p' "$readme")
[ -n "$names" ] || { echo "no <!-- sweep-table: NAME --> blocks in $readme" >&2; exit 2; }
for n in $names; do
  f="$root/scenarios/sweeps/$n.yaml"
  [ -f "$f" ] || { echo "docs/robustness.md names sweep '$n', but $f does not exist" >&2; exit 2; }
  out="$tmp/$n"
  if [ -n "${READ_FROM:-}" ] && [ -f "$READ_FROM/$n/summary.md" ]; then
    out="$READ_FROM/$n"
  else
    echo "sweep $n ..." >&2
    "$bin" sweep "$f" -q --out "$out" "${jobs[@]}" >/dev/null || true  # a dropped case exits 1
  fi
  [ -f "$out/summary.md" ] || { echo "sweep $n wrote no summary.md" >&2; exit 1; }
  tail -n +2 "$out/summary.md" | sed 's/^## /### /' >"$tmp/$n.table"
done
awk -v dir="$tmp" '
  /^<!-- sweep-table: [A-Za-z0-9_]+ -->$/ {
    print; name = $3; file = dir "/" name ".table"
    while ((getline line < file) > 0) print line
    close(file); skipping = 1; next
  }
  /^<!-- \/sweep-table -->$/ { skipping = 0 }
  !skipping { print }
' "$readme" >"$tmp/page.md"
mv "$tmp/page.md" "$readme"
echo "docs/robustness.md: tables of $(echo $names | wc -w) sweeps regenerated" >&2
