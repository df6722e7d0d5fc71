#!/usr/bin/env bash
# Bad input through the command line: every case exits 2, says where and what
# ("file:line: key.path: what", or "--set k=v: key.path: what"), and writes nothing, neither in
# the run folder nor outside it (names like ../victim or an absolute path must not escape).
set -u
bin="$1"; src="$2"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT
work="$tmp/work"; logs="$tmp/logs"
mkdir -p "$work/here" "$logs"
cd "$work/here"
d="$src/tests/workbench/data"
hold="$src/scenarios/paper/hold_sphere.yaml"
fail() { echo "FAIL: $*" >&2; exit 1; }
n=0
# expect_of SUBCOMMAND SUBSTRING ARGS...: `inhand SUBCOMMAND ARGS` must exit 2 with SUBSTRING in
# its one-line message and write nothing
expect_of() {
  local sub="$1" want="$2"; shift 2
  n=$((n + 1))
  touch "$logs/stamp"
  sleep 0.01
  "$bin" "$sub" "$@" --quiet >"$logs/out" 2>"$logs/err"; local rc=$?
  [ $rc -eq 2 ] || fail "$sub $*: exit $rc, want 2 ($(cat "$logs/err"))"
  grep -qF -- "$want" "$logs/err" || fail "$sub $*: message '$(cat "$logs/err")' lacks '$want'"
  [ "$(wc -l <"$logs/err")" -eq 1 ] || fail "$sub $*: more than one line: $(cat "$logs/err")"
  local new; new="$(find "$tmp" -newer "$logs/stamp" -not -path "$logs*" -print)"
  [ -z "$new" ] || fail "$sub $*: wrote $new"
}
# expect SUBSTRING ARGS...: `inhand run ARGS`
expect() { expect_of run "$@"; }

# a scenario is a complete, single document
expect "$d/empty.yaml:1: empty (no keys)" "$d/empty.yaml"
expect "$d/comments_only.yaml:1: empty (no keys)" "$d/comments_only.yaml"
expect "$d: is a directory, not a scenario file" "$d"
expect "/dev/null: not a regular file" /dev/null
expect "$d/include_dir.yaml:2: include: '" "$d/include_dir.yaml"
expect "$d/two_documents.yaml:4: a second YAML document" "$d/two_documents.yaml"
expect "$d/duplicate_key.yaml:5: object.mass: duplicate key (also at line 3)" "$d/duplicate_key.yaml"
expect "$d/non_scalar_key.yaml:3: object: a key must be a plain name" "$d/non_scalar_key.yaml"
expect "$d/unterminated_quote.yaml:1: unterminated quote" "$d/unterminated_quote.yaml"
expect "$d/no_controller.yaml:1: controller.type: missing" "$d/no_controller.yaml"
expect "$d/include_unknown_top.yaml:3: zz_key: unknown key" "$d/include_unknown_top.yaml"
# values that cannot lie, a work budget
expect "$d/control_rate_400.yaml:3: control_rate: must divide the physics rate 1000 Hz" \
  "$d/control_rate_400.yaml"
expect "$d/tiny_timestep.yaml:4: physics.timestep: must be [1e-05, 0.01], got 1e-09" \
  "$d/tiny_timestep.yaml"
expect "$d/long_run.yaml:3: duration: 3600 s at physics.timestep 0.0001 s is 3.6e+07 physics steps" \
  "$d/long_run.yaml"
# (a control period of 1e303 steps ran at 1000 Hz; 2147483648 was "must be [0, 2.14748e+09]")
expect "--set control_rate=1e-300: control_rate: must be [1, 10000], got 1e-300" \
  "$hold" --set control_rate=1e-300
expect "--set seed=2147483648: seed: must be [0, 2147483647], got 2147483648" \
  "$hold" --set seed=2147483648
# every --set error names the override
expect "--set duration=: duration: empty value" "$hold" --set duration=
expect "--set cameras[99999999999].fovy=1: cameras[99999999999].fovy: bad list index" \
  "$hold" --set 'cameras[99999999999].fovy=1'
expect "--set controller.q_close.T[0]=5: controller.q_close.T[0]: must be [-3.2, 3.2], got 5" \
  "$hold" --set 'controller.q_close.T[0]=5'
expect "--set hand.urdf=/etc/passwd: hand.urdf: not a usable hand URDF" \
  "$hold" --set hand.urdf=/etc/passwd
# bounded parsing: the 623-byte alias file, refused within 0.5 s of the load (the process
# itself takes longer to start: its libraries)
start=$(date +%s.%N)
expect "$d/aliases.yaml:8: e.f: aliases expand to more than 100000 nodes" "$d/aliases.yaml"
base_start=$(date +%s.%N)
expect "$d/empty.yaml:1:" "$d/empty.yaml"
end=$(date +%s.%N)
awk -v a="$start" -v b="$base_start" -v c="$end" 'BEGIN { exit !((b - a) - (c - b) < 0.5) }' ||
  fail "the alias file took $(awk -v a="$start" -v b="$base_start" 'BEGIN{print b-a}') s"
# ... and within 50 MB: the least address space (ulimit -v, to 1 MB) in which `validate` gives an
# empty file's refusal, then the alias file with 50 MB more (it took 3.4 GB, then bad_alloc).
# Not under ASan, which reserves terabytes of shadow memory.
refuses() {  # refuses KB FILE SUBSTRING: under `ulimit -v KB`, exit 2 with SUBSTRING
  { (ulimit -v "$1" && exec "$bin" validate "$2" >/dev/null 2>"$logs/lim"); } 2>/dev/null
  [ $? -eq 2 ] && grep -qF -- "$3" "$logs/lim"
}
if [ -n "${ASAN_OPTIONS:-}" ]; then
  echo "note: an ASan build: the alias file's memory bound is checked without ASan only"
else
  lo=0; hi=$((16 * 1024 * 1024))
  refuses $hi "$d/empty.yaml" "empty (no keys)" || fail "validate of empty.yaml under 16 GB"
  while [ $((hi - lo)) -gt 1024 ]; do
    mid=$(((lo + hi) / 2))
    if refuses $mid "$d/empty.yaml" "empty (no keys)"; then hi=$mid; else lo=$mid; fi
  done
  refuses $((hi + 50 * 1024)) "$d/aliases.yaml" "aliases expand to more than 100000 nodes" ||
    fail "the alias file is not refused within 50 MB more than an empty file needs ($hi KB): $(cat "$logs/lim")"
  n=$((n + 1))
fi
# names that cannot escape: nothing appears outside the run folder (or anywhere)
expect "$d/name_escape.yaml:2: name: must be 1-100 letters" "$d/name_escape.yaml"
expect "--set name=../victim: name: must be 1-100 letters" "$hold" --set name=../victim
expect "--set name=$work/abs: name: must be 1-100 letters" "$hold" --set "name=$work/abs"
expect "--set name='': name: must be 1-100 letters" "$hold" --set "name=''"
expect "$d/camera_injection.yaml:4: cameras[0].name: must be 1-100 letters" \
  "$d/camera_injection.yaml"
# a sweep file is checked as a scenario file is, and its name (runs/sweeps/<name>) cannot escape
sw="$tmp/sweeps"; mkdir -p "$sw"
printf 'scenario: %s\nname: ../../victim\nseeds: [1]\n' "$hold" >"$sw/escape.yaml"
expect_of sweep "$sw/escape.yaml:2: name: must be 1-100 letters" "$sw/escape.yaml"
printf 'scenario: %s\nname: dup\nseeds: [1]\nseeds: [2]\n' "$hold" >"$sw/dup.yaml"
expect_of sweep "$sw/dup.yaml:4: seeds: duplicate key (also at line 3)" "$sw/dup.yaml"
printf 'scenario: %s\nname: [a]\nseeds: [1]\n' "$hold" >"$sw/list_name.yaml"
expect_of sweep "$sw/list_name.yaml:2: name: must be a plain value, not a list or mapping" \
  "$sw/list_name.yaml"
[ ! -e "$work/victim" ] && [ ! -e "$work/abs" ] && [ ! -e "$work/here/runs" ] ||
  fail "something was written: $(find "$work")"
echo "bad input: $n cases ok"
