#!/usr/bin/env bash
# The layering as a test (ARCHITECTURE.md "Boundaries that matter"): Debian installs the MuJoCo,
# GL, EGL, OpenCV and cairo headers system-wide, so a stray include still compiles and only a
# call fails at link. This test makes the boundary a fact:
#   - under core/, only core/sim/ includes MuJoCo; nothing under core/ includes GL, EGL, GLFW,
#     OpenCV or cairo; yaml-cpp only in core/scenario/;
#   - the controller side (core/common, core/model, core/control, core/task, core/trace) never
#     includes core/scenario, core/sim, render/ or app/;
#   - inside it the layers only look down: core/common includes no other layer, core/model only
#     core/common, core/control never core/task (the task layer drives the local controller,
#     not the other way round);
#   - the controller library itself (core/common, core/model, core/control, core/task) never
#     includes core/trace/: the trace and its ground-truth evaluator (metrics) sit above the
#     controller (CMake target inhand_trace, not inhand_core), so a controller that read the
#     evaluator, or the true values it is fed, cannot be written.
set -u
src="${1:?usage: check_boundaries.sh SOURCE_DIR [--self-test]}"
if [ "${2:-}" = "--self-test" ]; then
  # the check itself can fail: a planted MuJoCo include in the controller, an upward include
  # from the local controller into the task layer, or the evaluator included by the task layer,
  # must be reported
  tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
  for plant in 'core/control/pose_estimator.h:#include <mujoco/mujoco.h>' \
               'core/control/pose_estimator.h:#include "core/task/primitives.h"' \
               'core/task/primitives.h:#include "core/trace/metrics.h"'; do
    rm -rf "$tmp/core"; cp -r "$src/core" "$tmp/"
    echo "${plant#*:}" >>"$tmp/${plant%%:*}"
    if "$0" "$tmp" 2>/dev/null; then
      echo "self-test: a planted violation passed: $plant" >&2; exit 1
    fi
  done
  echo "boundaries self-test: ok"; exit 0
fi
cd "$src" || exit 2
status=0
report() {  # report TITLE LINES
  [ -z "$2" ] && return
  printf 'boundary violated: %s\n%s\n' "$1" "$2" >&2
  status=1
}
inc='^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]'
report "MuJoCo outside core/sim" \
  "$(grep -rnE "$inc"'mujoco/' core | grep -v '^core/sim/')"
report "GL/EGL/GLFW/OpenCV/cairo under core/" \
  "$(grep -rnE "$inc"'(EGL/|GL/|GLFW/|opencv2/|cairo)' core)"
report "yaml-cpp outside core/scenario" \
  "$(grep -rnE "$inc"'yaml-cpp/' core | grep -v '^core/scenario/')"
report "the controller side includes the scenario, simulation, render or app layer" \
  "$(grep -rnE "$inc"'(core/scenario/|core/sim/|render/|app/)' \
     core/common core/model core/control core/task core/trace)"
report "core/common includes another layer" \
  "$(grep -rnE "$inc"'core/(model|control|task|trace)/' core/common)"
report "core/model includes a layer above it" \
  "$(grep -rnE "$inc"'core/(control|task|trace)/' core/model)"
report "core/control includes the task layer above it" \
  "$(grep -rnE "$inc"'core/task/' core/control)"
report "the controller library includes the trace or its ground-truth evaluator" \
  "$(grep -rnE "$inc"'core/trace/' core/common core/model core/control core/task)"
[ $status -eq 0 ] && echo "boundaries: ok"
exit $status
