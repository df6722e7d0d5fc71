#!/usr/bin/env bash
# A run's folder under the faults a user meets: two runs into one folder, Ctrl-C (SIGINT) and
# SIGTERM during a run with video, a run with video that fails, SIGKILL mid-run and right after
# metrics.json. After each:
# the exit code, what the manifest says, and what plot/diff say when they read the folder.
set -u
bin="$1"; src="$2"
work="$(mktemp -d)"; pids=()
trap 'for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
scn="$src/scenarios/paper/hold_sphere.yaml"
status() { sed -n 's/^  "status": "\(.*\)",*$/\1/p' "$1/manifest.json"; }
# waits (up to 60 s) until the file exists and holds at least N bytes
wait_for() {
  for _ in $(seq 6000); do
    [ -f "$1" ] && [ "$(stat -c %s "$1")" -ge "${2:-1}" ] && return 0
    sleep 0.01
  done
  fail "timed out waiting for $1"
}

# --- two runs into one folder: the second is refused naming the first; the first is intact
"$bin" run "$scn" --out A --quiet --set duration=3 --set outputs.figures=false 2>a_err.txt &
a=$!; pids+=("$a")
wait_for A/trace.partial.csv 1
# The first run takes well under a second on a quiet machine, so it is paused (SIGSTOP) while
# the second one tries the folder: the folder is then held for certain, not by a race.
kill -STOP "$a"
[ -f A/trace.partial.csv ] || fail "the first run finished before it could be paused"
"$bin" run "$scn" --out A --quiet --set duration=1 2>b_err.txt; rc=$?
kill -CONT "$a"
[ $rc -eq 2 ] || fail "a second run into a held folder must exit 2, got $rc"
grep -q "A: in use by another run (pid $a on " b_err.txt || fail "refusal must name the holder: $(cat b_err.txt)"
wait "$a" || fail "the first run failed: $(cat a_err.txt)"
[ "$(status A)" = complete ] || fail "first run's manifest: $(status A)"
"$bin" run "$scn" --out ref --quiet --set duration=3 --set outputs.figures=false || fail "reference run"
"$bin" diff A ref/trace.csv >d.txt || fail "the first run's trace is not intact: $(cat d.txt)"
cmp -s A/metrics.json ref/metrics.json || fail "the first run's metrics differ from a lone run's"
[ ! -e A/.inhand.lock ] || fail "the lock file outlived the run"

# --- Ctrl-C during a run with video: interrupted manifest, a video that plays, a plot
"$bin" run "$scn" --out int --quiet --set outputs.video=true --set outputs.width=160 \
  --set outputs.height=120 --set outputs.fps=20 2>int_err.txt &
p=$!; pids+=("$p")
wait_for int/trace.partial.csv 200000
kill -INT "$p"; wait "$p"; rc=$?
[ $rc -eq 130 ] || fail "SIGINT must exit 130, got $rc: $(cat int_err.txt)"
[ "$(status int)" = interrupted ] || fail "manifest after SIGINT says '$(status int)'"
grep -q '"signal": "SIGINT"' int/manifest.json || fail "manifest names no signal"
grep -q "interrupted by SIGINT at t=" int_err.txt || fail "message: $(cat int_err.txt)"
[ -f int/video.partial.mp4 ] && [ ! -e int/video.mp4 ] && [ ! -e int/metrics.json ] \
  || fail "an interrupted run keeps video.partial.mp4 and writes no metrics: $(ls int)"
t_reached=$(sed -n 's/^  "simulated_seconds": \(.*\),$/\1/p' int/manifest.json)
if command -v ffprobe >/dev/null; then
  frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries \
    stream=codec_name,nb_read_frames -of csv=p=0 int/video.partial.mp4) \
    || fail "ffprobe cannot read the interrupted run's video"
  n=${frames#h264,}
  want=$(awk -v t="$t_reached" 'BEGIN { printf "%d", t * 20 + 1 }')
  [ "${frames%%,*}" = h264 ] && [ "$n" -ge $((want - 1)) ] && [ "$n" -le $((want + 1)) ] \
    || fail "video of the interrupted run: '$frames', want h264 with about $want frames (t=$t_reached s)"
else
  echo "note: no ffprobe, the interrupted video was not probed"
fi
"$bin" plot int >plot.txt 2>plot_err.txt || fail "plot of an interrupted run: $(cat plot_err.txt)"
grep -q "int is not a finished run (interrupted by SIGINT at t=" plot_err.txt \
  || fail "plot must say the run is incomplete: $(cat plot_err.txt)"
ls int/figures/*.png >/dev/null 2>&1 || fail "plot drew no figures of the partial trace"
"$bin" diff int int/trace.partial.csv >/dev/null 2>diff_err.txt || fail "diff of the partial trace with itself"
grep -q "not a finished run" diff_err.txt || fail "diff must say the run is incomplete: $(cat diff_err.txt)"
"$bin" render int --camera side --width 96 --height 64 >/dev/null 2>render_err.txt ||
  fail "render of an interrupted run: $(cat render_err.txt)"
grep -q "int is not a finished run (interrupted by SIGINT at t=.*render reads the partial trace" \
  render_err.txt || fail "render must say the run is incomplete: $(cat render_err.txt)"
if command -v xvfb-run >/dev/null; then
  xvfb-run -a "$bin" view int --script "step 2; quit" --width 160 --height 120 >/dev/null \
    2>view_err.txt || fail "view of an interrupted run: $(cat view_err.txt)"
  grep -q "int is not a finished run (interrupted by SIGINT at t=.*view reads the partial trace" \
    view_err.txt || fail "view must say the run is incomplete: $(cat view_err.txt)"
else
  echo "note: no xvfb-run, view of the interrupted run was not checked"
fi

# --- a run that fails (the simulation diverges) with video: exit 1, not a crash (the world went
# with the exception while the video thread still drew from it: exit 139, a "running" manifest)
"$bin" run "$src/tests/workbench/data/diverge.yaml" --out div --quiet --set outputs.video=true \
  --set outputs.width=160 --set outputs.height=120 --set outputs.fps=20 2>div_err.txt; rc=$?
[ $rc -eq 1 ] || fail "a diverging run with video must exit 1, got $rc: $(cat div_err.txt)"
[ "$(status div)" = failed ] || fail "manifest of the diverged run says '$(status div)'"
[ -f div/video.partial.mp4 ] && [ ! -e div/video.mp4 ] && [ ! -e div/metrics.json ] ||
  fail "a failed run keeps video.partial.mp4 and writes no metrics: $(ls div)"
if command -v ffprobe >/dev/null; then
  ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 \
    div/video.partial.mp4 >frames.txt || fail "the failed run's video does not play"
  [ "$(cat frames.txt)" -gt 20 ] || fail "the failed run's video has $(cat frames.txt) frames"
fi

# --- SIGTERM: exit 143, interrupted
"$bin" run "$scn" --out term --quiet --set outputs.figures=false 2>/dev/null &
p=$!; pids+=("$p")
wait_for term/trace.partial.csv 100000
kill -TERM "$p"; wait "$p"; rc=$?
[ $rc -eq 143 ] || fail "SIGTERM must exit 143, got $rc"
[ "$(status term)" = interrupted ] || fail "manifest after SIGTERM says '$(status term)'"

# --- SIGKILL mid-run: the manifest still says running, the trace's rows read, plot says so
"$bin" run "$scn" --out kill --quiet --set outputs.figures=false 2>/dev/null &
p=$!; pids+=("$p")
wait_for kill/trace.partial.csv 300000
kill -9 "$p"; wait "$p" 2>/dev/null
[ "$(status kill)" = running ] || fail "a killed run's manifest says '$(status kill)'"
"$bin" plot kill >/dev/null 2>plot_err.txt || fail "plot of a killed run: $(cat plot_err.txt)"
grep -q "no process holds the folder (killed or crashed)" plot_err.txt \
  || fail "plot must say the run was killed: $(cat plot_err.txt)"
"$bin" run "$scn" --out kill --quiet --set duration=0.2 2>err.txt; rc=$?
[ $rc -eq 2 ] && grep -q "holds a previous run (incomplete" err.txt \
  || fail "a killed run's folder must be refused without --force ($rc): $(cat err.txt)"
# (0.2 s: the human still holds the object, an honest never_released outcome, exit 1)
"$bin" run "$scn" --out kill --quiet --set duration=0.2 --force 2>/dev/null; rc=$?
[ $rc -le 1 ] || fail "--force over a killed run ($rc)"
[ "$(status kill)" = complete ] || fail "the forced run's manifest"

# --- SIGKILL right after metrics.json (while figures are drawn): never looks complete
"$bin" run "$scn" --out late --quiet --set duration=0.5 2>/dev/null &
p=$!; pids+=("$p")
wait_for late/metrics.json 1
kill -9 "$p"; wait "$p" 2>/dev/null
st=$(status late)
if [ "$st" = complete ]; then
  echo "note: the run finished before SIGKILL landed; the after-metrics case was not reached"
else
  [ "$st" = running ] || fail "killed after metrics.json, the manifest says '$st'"
  "$bin" diff late late/trace.csv >/dev/null 2>diff_err.txt
  grep -q "killed or crashed" diff_err.txt || fail "diff must say the run was killed: $(cat diff_err.txt)"
fi
echo "run lifecycle: ok"
