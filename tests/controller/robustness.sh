#!/usr/bin/env bash
# Robustness of the local manipulation controller with its gains untouched: the Fig. 8 sphere
# scenario over sphere radius, mass and friction; prints a markdown table from each run's
# ground-truth metrics.json. A tool, not a ctest test (about 2 s per run).
#
#   tests/controller/robustness.sh [path/to/inhand] [runs-dir] [--set key=value ...]
#
# Further arguments go to every run (e.g. --set physics.cone=pyramidal to compare physics).
# Friction: MuJoCo takes the larger of the two geoms' coefficients, so the object's friction
# alone can only raise the contact's above the pads' 1.0; the runs set the pads' friction
# (hand.friction) to the same value, which makes the pair's coefficient that value.
# The object's centre stays where the human holds it; the fingers find the surface.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-$root/build/default/app/inhand}"
out="${2:-$root/runs/robustness}"
extra=("${@:3}")
scenario="$root/scenarios/paper/fig8_sphere_rotate_x.yaml"
mkdir -p "$out"

row() {  # name radius mass friction
  local name=$1 r=$2 m=$3 mu=$4 dir="$out/$1"
  "$bin" run "$scenario" --out "$dir" -q --set outputs.figures=false \
    --set object.radius="$r" --set object.mass="$m" \
    --set "object.friction=[$mu,0.005,0.0001]" --set hand.friction="$mu" "${extra[@]}" >/dev/null 2>&1 ||
    { echo "| $r | $m | $mu | run failed | | | |"; return; }
  python3 - "$dir/metrics.json" "$r" "$m" "$mu" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
o = m.get("orientation", {})
rel = [m["fingers"][f].get("grip_force_rms_error_rel", float("nan")) for f in "TFMR"]
worst = max(range(4), key=lambda i: rel[i])
print("| %s | %s | %s | %s | %.4f | %.4f | %.3f (%s) |" % (
    sys.argv[2], sys.argv[3], sys.argv[4], "yes" if m["dropped"] else "no",
    o.get("rms_error_rad", float("nan")), o.get("final_error_rad", float("nan")),
    rel[worst], "TFMR"[worst]))
PY
}

echo "| radius [m] | mass [kg] | friction | dropped | orientation RMS [rad] | final [rad] | worst grip-force RMS rel |"
echo "|---|---|---|---|---|---|---|"
for r in 0.02 0.025 0.03 0.035; do row "r$r" "$r" 0.05 1.0; done
for m in 0.02 0.1 0.2; do row "m$m" 0.025 "$m" 1.0; done
for mu in 0.5 0.8 1.2; do row "mu$mu" 0.025 0.05 "$mu"; done
