#!/usr/bin/env bash
# The command line as a user drives it: validate, export-scene, run, diff, exit codes.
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
if command -v mujoco-compile >/dev/null; then
  mujoco-compile scene.xml scene.mjb >/dev/null 2>&1 || fail "mujoco-compile rejects the exported scene"
fi

"$bin" run "$scn" --out run1 --quiet --set duration=1.0 --set outputs.figures=false || fail "run"
[ -f run1/trace.csv ] && [ -f run1/metrics.json ] && [ -f run1/manifest.json ] || fail "run outputs"
grep -q '"status": "complete"' run1/manifest.json || fail "manifest status"
grep -q "duration: 1" run1/scenario.resolved.yaml || fail "resolved scenario lacks the override"

"$bin" diff run1 run1/trace.csv >diff.txt || fail "diff of a trace with itself: $(cat diff.txt)"
grep -q "traces match" diff.txt || fail "diff wording"
"$bin" run "$scn" --out run2 --quiet --set duration=1.0 --set outputs.figures=false \
  --set object.mass=0.06 || fail "run 2"
"$bin" diff run2 run1/trace.csv >diff.txt; rc=$?
[ $rc -eq 1 ] || fail "diff of different traces must exit 1, got $rc"
grep -q "first divergence at t=" diff.txt || fail "diff must name the first divergence: $(cat diff.txt)"

"$bin" run "$scn" --out run3 --quiet --set object.mass=-3 2>err.txt; rc=$?
[ $rc -eq 2 ] || fail "bad override must exit 2, got $rc"
grep -q "object.mass: must be" err.txt || fail "override message: $(cat err.txt)"
# video, figures, then the same run re-rendered from its trace and re-plotted
"$bin" run "$scn" --out vid --quiet --set duration=1.0 --set outputs.video=true \
  --set outputs.width=160 --set outputs.height=120 --set outputs.fps=20 || fail "run with video"
[ -f vid/video.mp4 ] && [ ! -e vid/video.partial.mp4 ] || fail "video.mp4 missing or partial left"
ls vid/figures/*.svg >/dev/null 2>&1 || fail "a run writes figures"
if command -v ffprobe >/dev/null; then
  info=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries \
    stream=codec_name,pix_fmt,width,height,nb_read_frames -of csv=p=0 vid/video.mp4)
  [ "$info" = "h264,160,120,yuv420p,21" ] || fail "ffprobe says '$info', want h264,160,120,yuv420p,21"
fi
"$bin" render vid --camera side --width 96 --height 64 >render.txt 2>&1 || fail "render: $(cat render.txt)"
[ -f vid/video.side.mp4 ] || fail "render wrote no video.side.mp4"
"$bin" render vid --camera nosuch 2>err.txt; rc=$?
[ $rc -eq 2 ] || fail "render with an unknown camera must exit 2, got $rc"
grep -q "nosuch" err.txt || fail "unknown camera message: $(cat err.txt)"
rm -rf vid/figures
"$bin" plot vid >/dev/null || fail "plot"
ls vid/figures/*.png >/dev/null 2>&1 || fail "plot wrote no figures"

[ ! -e MUJOCO_LOG.TXT ] || fail "MuJoCo wrote MUJOCO_LOG.TXT"
echo "cli smoke: ok"
