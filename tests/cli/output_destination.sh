#!/usr/bin/env bash
# Output destinations are checked before anything runs: an empty --out, an --out that is a
# file (or under one) or a file name taken by a folder is bad input (exit 2, key '--out'), for
# every command that writes, and nothing is written. A run's trace.csv and summary.json
# appear together or not at all: a disk that fills up at the second file leaves neither (and
# an earlier pair untouched) and says "No space left on device".
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp"  # an empty --out must not mean here either

# A run that would diverge after a second of simulation: only a check made before the run
# can give exit status 2 and the --out message instead of 3.
sed -E -e "s#^vehicle *=.*#vehicle = \"$src/data/vehicles/sprite200.toml\"#" \
  -e 's/^duration_s *=.*/duration_s = 20.0/' -e 's/^u_r_mps *=.*/u_r_mps = 2.5\ntheta_deg = 79.0/' \
  -e '/^\[depth\]/,$ s/^fixed_fin_deg *=.*/fixed_fin_deg = 30.0/' \
  "$src/data/scenarios/turning.toml" >"$tmp/diverge.toml"
sed -E -e "s#^vehicle *=.*#vehicle = \"$src/data/vehicles/sprite200.toml\"#" \
  -e 's/^duration_s *=.*/duration_s = 20.0/' "$src/data/scenarios/case1.toml" >"$tmp/short.toml"
echo "a file" >"$tmp/file"
mkdir -p "$tmp/taken/trace.csv"
before=$(ls -A "$tmp")
root_had_trace=0; [[ -e /trace.csv ]] && root_had_trace=1

# expect_refused TEXT ARGS...: exit 2, one line naming key '--out' (or --report) and TEXT.
expect_refused() {
  local text="$1"; shift
  local rc=0 err
  err=$("$bin" "$@" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "'$*': exit $rc, expected 2: $err"
  grep -qE "^error: command line: key '--(out|report)': " <<<"$err" || fail "'$*': message: $err"
  grep -qF -- "$text" <<<"$err" || fail "'$*': no \"$text\" in: $err"
}
for command in "run $tmp/diverge.toml" "turn" "reproduce --no-plots --report ''" "calibrate"; do
  # shellcheck disable=SC2086  # the command and its arguments
  eval set -- $command
  expect_refused "the folder name is empty" "$@" --out ''
  expect_refused "'$tmp/file' exists and is not a folder" "$@" --out "$tmp/file"
  expect_refused "'$tmp/file' is a file, so the folder '$tmp/file/sub' cannot be made" \
    "$@" --out "$tmp/file/sub"
done
expect_refused "'$tmp/taken/trace.csv' is a folder" run "$tmp/diverge.toml" --out "$tmp/taken"
expect_refused "'$tmp/taken' is a folder" reproduce --out "$tmp/r" --report "$tmp/taken"
[[ "$(ls -A "$tmp")" == "$before" ]] || fail "a refused command wrote: $(ls -A "$tmp")"
[[ "$(cat "$tmp/file")" == "a file" ]] || fail "the file in the way was changed"
[[ $root_had_trace -eq 1 || ! -e /trace.csv ]] || fail "an empty --out wrote /trace.csv"

# The disk fills up at the second file: neither appears, an earlier pair stays as it was.
"$bin" run "$tmp/short.toml" --out "$tmp/out" >/dev/null || fail "first run exited $?"
cp "$tmp/out/trace.csv" "$tmp/old_trace.csv"; cp "$tmp/out/summary.json" "$tmp/old_summary.json"
sed -i -E 's/^duration_s *=.*/duration_s = 10.0/' "$tmp/short.toml"
ln -s /dev/full "$tmp/out/summary.json.partial"
rc=0; err=$("$bin" run "$tmp/short.toml" --out "$tmp/out" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 1 ]] || fail "full disk: exit $rc, expected 1: $err"
grep -qF "cannot write $tmp/out/summary.json: No space left on device" <<<"$err" ||
  fail "full disk: message: $err"
[[ "$(ls -A "$tmp/out")" == "$(printf 'summary.json\ntrace.csv')" ]] ||
  fail "full disk: left $(ls -A "$tmp/out")"
cmp -s "$tmp/out/trace.csv" "$tmp/old_trace.csv" && cmp -s "$tmp/out/summary.json" "$tmp/old_summary.json" ||
  fail "full disk: the earlier pair was changed"
# Into a fresh folder: nothing at all.
mkdir "$tmp/fresh"; ln -s /dev/full "$tmp/fresh/summary.json.partial"
rc=0; "$bin" run "$tmp/short.toml" --out "$tmp/fresh" >/dev/null 2>&1 || rc=$?
[[ $rc -eq 1 && -z "$(ls -A "$tmp/fresh")" ]] || fail "full disk, fresh folder: exit $rc, left $(ls -A "$tmp/fresh")"
echo "ok"
