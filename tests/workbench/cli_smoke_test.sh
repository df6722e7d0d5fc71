#!/usr/bin/env bash
# The command line as a user drives it: validate, export-scene, run, diff, exit codes, the
# ./inhand wrapper from another folder, --version, --help, --log-level, --force.
set -u
bin="$1"; src="$2"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
scn="$src/scenarios/paper/hold_sphere.yaml"

"$bin" validate "$scn" >out.txt 2>&1 || fail "validate: $(cat out.txt)"
grep -q ": ok" out.txt || fail "validate did not say ok"

"$bin" validate "$src/tests/workbench/data/unknown_key.yaml" 2>err.txt; rc=$?
[ $rc -eq 2 ] || fail "bad scenario must exit 2, got $rc"
grep -q "unknown_key.yaml:4: object.masss: unknown key" err.txt || fail "message: $(cat err.txt)"

"$bin" export-scene "$scn" -o scene.xml >/dev/null || fail "export-scene"
grep -q "<mujoco" scene.xml || fail "scene.xml is not MJCF"
grep -q '<key name="initial" time="0" qpos="' scene.xml || fail "export-scene wrote no keyframe"
if command -v mujoco-compile >/dev/null; then
  mujoco-compile scene.xml scene.mjb >/dev/null 2>&1 || fail "mujoco-compile rejects the exported scene"
fi

"$bin" run "$scn" --out run1 --quiet --set duration=2.0 --set outputs.figures=false || fail "run"
[ -f run1/trace.csv ] && [ -f run1/metrics.json ] && [ -f run1/manifest.json ] || fail "run outputs"
grep -q '"status": "complete"' run1/manifest.json || fail "manifest status"
grep -q "duration: 2" run1/scenario.resolved.yaml || fail "resolved scenario lacks the override"

"$bin" diff run1 run1/trace.csv >diff.txt || fail "diff of a trace with itself: $(cat diff.txt)"
grep -q "traces match" diff.txt || fail "diff wording"
grep -q '"mujoco_version": "2.2.2"' run1/manifest.json || fail "manifest mujoco_version"
grep -q '"overrides": \[' run1/manifest.json && grep -q '"duration=2.0"' run1/manifest.json \
  || fail "manifest lacks the --set overrides"
grep -q '"command_line": ".*inhand run .*--out run1' run1/manifest.json || fail "manifest command line"
grep -Eq '"started_utc": "[0-9-]+T[0-9:]+Z"' run1/manifest.json || fail "manifest UTC start time"
grep -Eq '"compiler": "(GCC|Clang) [0-9]' run1/manifest.json || fail "manifest compiler name"

# an existing run folder is refused (nothing deleted) unless --force
"$bin" run "$scn" --out run1 --quiet --set duration=0.5 2>err.txt; rc=$?
[ $rc -eq 2 ] || fail "a run into a finished run's folder must exit 2, got $rc"
grep -q "run1: holds a previous run (complete); pass --force" err.txt || fail "refusal: $(cat err.txt)"
grep -q "duration: 2" run1/scenario.resolved.yaml || fail "the refused run touched the folder"
"$bin" run "$scn" --out run1 --quiet --set duration=1.8 --set outputs.figures=false --force \
  || fail "--force"
grep -q "duration: 1.8" run1/scenario.resolved.yaml || fail "--force did not replace the run"
"$bin" run "$scn" --out run1 --quiet --set duration=2.0 --set outputs.figures=false --force \
  || fail "--force back"

# the README's example: a full-rate run against the 25x-decimated golden, aligned by time
"$bin" run "$scn" --out full --quiet --set outputs.figures=false || fail "full hold_sphere run"
"$bin" diff full "$src/tests/workbench/golden/hold_sphere.csv" \
  --tol 'finger/*=0.05,obj/*=5e-4,joint/*=5e-3' >diff.txt \
  || fail "README diff example: a full-rate run must match the decimated golden: $(cat diff.txt)"
grep -q "traces match: .* at 141 golden times" diff.txt || fail "diff wording: $(cat diff.txt)"
"$bin" diff --help >help.txt
grep -q "default-tol FLOAT=1e-09 .*no --tol entry names" help.txt || fail "diff --help must state the default tolerance"
"$bin" run "$scn" --out run2 --quiet --set duration=2.0 --set outputs.figures=false \
  --set object.mass=0.06 || fail "run 2"
"$bin" diff run2 run1/trace.csv >diff.txt; rc=$?
[ $rc -eq 1 ] || fail "diff of different traces must exit 1, got $rc"
grep -q "first divergence at t=" diff.txt || fail "diff must name the first divergence: $(cat diff.txt)"

"$bin" run "$scn" --out run3 --quiet --set object.mass=-3 2>err.txt; rc=$?
[ $rc -eq 2 ] || fail "bad override must exit 2, got $rc"
grep -q "object.mass: must be" err.txt || fail "override message: $(cat err.txt)"
# video, figures, then the same run re-rendered from its trace and re-plotted
"$bin" run "$scn" --out vid --quiet --set duration=2.0 --set outputs.video=true \
  --set outputs.width=160 --set outputs.height=120 --set outputs.fps=20 || fail "run with video"
[ -f vid/video.mp4 ] && [ ! -e vid/video.partial.mp4 ] || fail "video.mp4 missing or partial left"
ls vid/figures/*.svg >/dev/null 2>&1 || fail "a run writes figures"
if command -v ffprobe >/dev/null; then
  info=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries \
    stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 vid/video.mp4)
  [ "$info" = "h264,160,120,yuv420p,41" ] || fail "ffprobe says '$info', want h264,160,120,yuv420p,41"
fi
"$bin" render vid --camera side --width 96 --height 64 >render.txt 2>&1 || fail "render: $(cat render.txt)"
[ -f vid/video.side.mp4 ] || fail "render wrote no video.side.mp4"
"$bin" render vid --camera nosuch 2>err.txt; rc=$?
[ $rc -eq 2 ] || fail "render with an unknown camera must exit 2, got $rc"
grep -q "nosuch" err.txt || fail "unknown camera message: $(cat err.txt)"
rm -rf vid/figures
"$bin" plot vid >/dev/null || fail "plot"
ls vid/figures/*.png >/dev/null 2>&1 || fail "plot wrote no figures"
# --degrees redraws Fig. 8a only (its axis in degrees); the other figures are the same pictures
"$bin" plot vid --degrees -o deg >/dev/null || fail "plot --degrees"
cmp -s vid/figures/fig8a_rotation.png deg/fig8a_rotation.png && fail "--degrees left Fig. 8a as it was"
cmp -s vid/figures/contact_forces.png deg/contact_forces.png || fail "--degrees changed contact_forces"

# --version, --log-level
"$bin" --version >ver.txt || fail "--version"
grep -q "^inhand [0-9.]* (git " ver.txt && grep -q "MuJoCo 2.2.2" ver.txt || fail "--version: $(cat ver.txt)"
"$bin" --log-level debug run "$scn" --out dbg --quiet --set duration=2.0 2>dbg.txt || fail "debug run"
grep -q "^inhand: debug: dbg: locked (pid " dbg.txt || fail "--log-level debug shows no debug lines: $(cat dbg.txt)"
"$bin" run "$scn" --out dbg2 --quiet --set duration=2.0 2>dbg.txt || fail "info run"
[ ! -s dbg.txt ] || fail "the default level shows debug lines: $(cat dbg.txt)"
"$bin" --log-level loud validate "$scn" 2>err.txt; rc=$?
[ $rc -eq 2 ] && grep -q "log-level" err.txt || fail "an unknown log level must exit 2 ($rc): $(cat err.txt)"
rm dbg/manifest.json  # a folder without a manifest: readers warn, unless told to be quiet
"$bin" plot dbg 2>err.txt >/dev/null && grep -q "warning: dbg is not a finished run" err.txt \
  || fail "plot without a manifest: $(cat err.txt)"
"$bin" --log-level error plot dbg 2>err.txt >/dev/null && [ ! -s err.txt ] \
  || fail "--log-level error must hide warnings: $(cat err.txt)"

# the ./inhand wrapper: clean --help, and paths relative to the caller's folder
"$src/inhand" --help >help.txt 2>&1 || fail "./inhand --help"
grep -q "set -euo\|here=" help.txt && fail "./inhand --help prints shell code: $(cat help.txt)"
grep -q "./inhand test" help.txt && grep -q "Subcommands:" help.txt || fail "./inhand --help: $(cat help.txt)"
mkdir -p elsewhere/sub && cp "$scn" elsewhere/
(cd elsewhere/sub && INHAND_BIN="$bin" "$src/inhand" run "$scn" --out rel --quiet \
  --set duration=2.0 --set outputs.figures=false) || fail "wrapper run from another folder"
[ -f elsewhere/sub/rel/manifest.json ] || fail "--out rel did not land in the caller's folder"
(cd "$src/scenarios" && INHAND_BIN="$bin" ../inhand validate paper/hold_sphere.yaml >/dev/null) \
  || fail "a scenario path relative to the caller's folder"

# runs that end badly exit 1 and say how they ended in metrics.json and the manifest:
# a grasp that cannot become stable in its timeout (never released) and a task past its own
fig8="$src/scenarios/paper/fig8_sphere_rotate_x.yaml"
"$bin" run "$fig8" --out never --quiet --set outputs.figures=false \
  --set controller.grasp.timeout=0.3 2>err.txt; rc=$?
[ $rc -eq 1 ] || fail "a never-released run must exit 1, got $rc"
grep -q '"status": "never_released"' never/metrics.json || fail "metrics: $(cat never/metrics.json)"
grep -q '"status": "never_released"' never/manifest.json || fail "manifest lacks the outcome"
grep -q "outcome never_released" err.txt || fail "stderr: $(cat err.txt)"
"$bin" run "$fig8" --out stuck --quiet --set outputs.figures=false \
  --set 'controller.tasks[1].timeout=1.0' 2>err.txt; rc=$?
[ $rc -eq 1 ] || fail "a stuck run must exit 1, got $rc"
grep -q '"status": "stuck"' stuck/metrics.json || fail "metrics: $(cat stuck/metrics.json)"
grep -q '"reason": "task timeout in phase' stuck/manifest.json || fail "manifest: $(cat stuck/manifest.json)"

[ ! -e MUJOCO_LOG.TXT ] || fail "MuJoCo wrote MUJOCO_LOG.TXT"
echo "cli smoke: ok"
