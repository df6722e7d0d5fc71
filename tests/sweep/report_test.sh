#!/usr/bin/env bash
# The sweep's report.html in a real browser (headless Chromium): it loads from the file alone
# with no console error, every embedded plot decodes, and the case table and plots are there.
# Leaves a screenshot for a person to look at. Skipped (exit 77) without Chromium.
#
#   tests/sweep/report_test.sh path/to/inhand source-dir [screenshot.png]
set -euo pipefail
bin="$(realpath "$1")"
src="$(realpath "$2")"
shot="${3:-$PWD/sweep_report.png}"
browser="$(command -v chromium || command -v chromium-browser || true)"
[ -n "$browser" ] || { echo "SKIP: chromium not found (apt-get install chromium)"; exit 77; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# a sweep with one dropped case (a 1 kg sphere, beyond what the fingers can hold) and per-case
# figures to link; long enough for the task to finish (a shorter run is honestly `stuck`)
"$bin" sweep "$src/scenarios/paper/fig8_sphere_rotate_x.yaml" \
  --grid object.mass=0.05,1.0 --set duration=8 --set outputs.video=false -j 2 -q --out "$tmp/s"
[ -f "$tmp/s/report.html" ] || fail "no report"
# a storyboard (written by runs with video) is linked first: stand one in and collect again
cp "$tmp/s/cases/mass-0.05/figures/fig8a_rotation.png" "$tmp/s/cases/mass-0.05/storyboard.png"
"$bin" sweep --collect "$tmp/s" -q
grep -q 'href="cases/mass-0.05/storyboard.png">storyboard</a>' "$tmp/s/report.html" ||
  fail "storyboard not linked"
# only the report, copied away from the runs: the page must not need them to render
mkdir "$tmp/alone" && cp "$tmp/s/report.html" "$tmp/alone/"

run_browser() {  # page, then chromium arguments
  local page=$1
  shift
  timeout 120 "$browser" --headless=new --no-sandbox --disable-gpu --no-first-run \
    --user-data-dir="$tmp/profile" --enable-logging=stderr --v=0 "$@" "file://$page"
}
run_browser "$tmp/alone/report.html" --virtual-time-budget=5000 --dump-dom \
  > "$tmp/dom.html" 2> "$tmp/console.log" || fail "chromium failed: $(tail "$tmp/console.log")"
if grep -E 'CONSOLE|Uncaught|Failed to load resource' "$tmp/console.log"; then
  fail "console errors in the report"
fi
grep -q 'data-images="images=1 broken=0"' "$tmp/dom.html" ||
  fail "plots did not decode: $(grep -o 'data-images="[^"]*"' "$tmp/dom.html")"
grep -q '<table id="cases">' "$tmp/dom.html" || fail "no case table"
grep -q '<tr class="dropped">' "$tmp/dom.html" || fail "the 1 kg case is not marked dropped"
grep -q '<tr class="ok">' "$tmp/dom.html" || fail "the 50 g case is not marked ok"
grep -q 'href="cases/mass-0.05/figures/fig8a_rotation.png"' "$tmp/dom.html" ||
  fail "per-case figures not linked"
run_browser "$tmp/s/report.html" --hide-scrollbars --window-size=1100,1500 \
  --screenshot="$shot" 2> /dev/null > /dev/null
[ -s "$shot" ] || fail "no screenshot"
echo "PASS: report renders without console errors; screenshot $shot"
