#!/usr/bin/env bash
# A full disk, as `inhand run` meets it: small tmpfs folders (root only; exit 77, which ctest
# reports as skipped, where none can be mounted) that fill while the run holds its lock, streams
# its trace, draws its figures, and encodes its video. Each time: exit 1, the file and the system's message on
# stderr, a manifest that says failed and lists exactly the files there, no metrics.json, and
# what was kept whole (the trace's rows; a trace that was complete is the trace a lone run wrote).
set -u
bin="$1"; src="$2"
work="$(mktemp -d)"; mnt="$work/mnt"; mkdir -p "$mnt"
trap 'umount "$mnt" 2>/dev/null; rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
scn="$src/scenarios/paper/hold_sphere.yaml"
sets=(--set duration=1)
if ! mount -t tmpfs -o size=64k tmpfs "$mnt" 2>mount_err.txt; then
  echo "SKIP: cannot mount a small tmpfs here ($(cat mount_err.txt)): the full-disk runs did not run"
  exit 77
fi
umount "$mnt"

# a lone run on a roomy disk: what the folder holds, and how many 4 KiB pages a tmpfs needs for it
"$bin" run "$scn" --out ref --quiet "${sets[@]}" 2>err.txt; rc=$?
[ $rc -le 1 ] || fail "reference run ($rc): $(cat err.txt)"
pages() { find "$@" -type f -printf '%s\n' | awk '{ n += int(($1 + 4095) / 4096) } END { print n }'; }
before_figures=$(pages ref -not -path 'ref/figures/*' -not -name manifest.json -not -name metrics.json)
figures=$(pages ref/figures)
[ "$figures" -gt 20 ] || fail "the reference run drew no figures"

# FILES_OF DIR: the files the run left (the manifest aside), sorted, one line
files_of() { (cd "$1" && find . -type f ! -name manifest.json | sed 's|^\./||' | sort | tr '\n' ' '); }
manifest_files() {
  sed -n '/^  "files": \[/,/^  \]/p' "$1/manifest.json" | sed -n 's/^    "\(.*\)",*$/\1/p' | sort |
    tr '\n' ' '
}
status() { sed -n 's/^  "status": "\(.*\)",*$/\1/p' "$1/manifest.json" | head -1; }

# full_run KB: a run into a fresh tmpfs of KB KiB; leaves its exit code, stderr and folder
full_run() {
  mount -t tmpfs -o size="$1"k tmpfs "$mnt" || fail "mount ${1}k"
  "$bin" run "$scn" --out "$mnt/run" --quiet "${sets[@]}" 2>err.txt; rc=$?
}
# the checks every full-disk run passes; $1 the file that could not be written
expect_failed() {
  [ $rc -eq 1 ] || fail "a full disk must exit 1 ($1), got $rc: $(cat err.txt)"
  grep -q "$mnt/run/$1: cannot write.*: No space left on device" err.txt ||
    fail "stderr must name $1 and the system's message: $(cat err.txt)"
  [ "$(status "$mnt/run")" = failed ] || fail "manifest status '$(status "$mnt/run")' ($1)"
  grep -q '"error": ".*No space left on device' "$mnt/run/manifest.json" ||
    fail "the manifest's error lacks the system's message ($1)"
  [ "$(manifest_files "$mnt/run")" = "$(files_of "$mnt/run")" ] ||
    fail "manifest lists '$(manifest_files "$mnt/run")', the folder holds '$(files_of "$mnt/run")' ($1)"
  [ ! -e "$mnt/run/metrics.json" ] || fail "a failed run left metrics.json ($1)"
  [ ! -e "$mnt/run/.inhand.lock" ] || fail "the lock outlived the run ($1)"
  "$bin" plot "$mnt/run" -o plots >/dev/null 2>plot_err.txt
  grep -q "is not a finished run (failed" plot_err.txt ||
    fail "plot must say the run failed: $(cat plot_err.txt)"
  rm -rf plots
}

# 1. no room for the lock file's space reserve: nothing but the (empty) folder is left
full_run 32
[ $rc -eq 1 ] || fail "no room for the lock: exit $rc, want 1: $(cat err.txt)"
grep -q "$mnt/run/.inhand.lock: cannot write: No space left on device" err.txt ||
  fail "no room for the lock: $(cat err.txt)"
[ -z "$(ls -A "$mnt/run" 2>/dev/null)" ] || fail "no room for the lock, yet it left $(ls -A "$mnt/run")"
umount "$mnt"

# 2. full while the trace streams: the partial trace keeps whole rows only
full_run $(((before_figures / 2 + 24) * 4))
expect_failed trace.partial.csv
"$bin" diff "$mnt/run" "$mnt/run/trace.partial.csv" >/dev/null 2>diff_err.txt ||
  fail "the partial trace does not read as whole rows: $(cat diff_err.txt)"
grep -q "cut" diff_err.txt && fail "the partial trace ends in a cut row: $(cat diff_err.txt)"
umount "$mnt"

# 3. full while the figures are drawn: the complete trace is kept, byte for byte a lone run's
full_run $(((before_figures + 24 + figures / 2) * 4))
fig=$(sed -n 's|.*/run/\(figures/[^:]*\): cannot write.*|\1|p' err.txt)
[ -n "$fig" ] || fail "the run did not fail on a figure: $(cat err.txt)"
expect_failed "$fig"
cmp -s "$mnt/run/trace.csv" ref/trace.csv || fail "the complete trace differs from a lone run's"
umount "$mnt"

# 4. full while the video is encoded (OpenCV's encoder reports nothing: the MP4 is checked), a
# small trace: the video cut short is kept as video.partial.mp4, never as video.mp4
vsets=(--set duration=2 --set outputs.video=true --set outputs.width=640 --set outputs.height=480
  --set outputs.figures=false --set outputs.storyboard=false --set outputs.trace_decimation=100)
"$bin" run "$scn" --out vref --quiet "${vsets[@]}" 2>err.txt; rc=$?
[ $rc -le 1 ] && [ -f vref/video.mp4 ] || fail "reference video run ($rc): $(cat err.txt)"
sets=("${vsets[@]}")
full_run $((($(pages vref -not -name video.mp4 -not -name manifest.json -not -name metrics.json) +
  24 + $(pages vref/video.mp4) / 2) * 4))
expect_failed video.mp4
[ -f "$mnt/run/video.partial.mp4" ] && [ ! -e "$mnt/run/video.mp4" ] ||
  fail "a video cut short must be video.partial.mp4: $(ls "$mnt/run")"
umount "$mnt"
echo "disk full: ok (lock, trace, $fig, video)"
