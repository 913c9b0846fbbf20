#!/usr/bin/env bash
# A run that fails or is interrupted never leaves a `.partial` file or a truncated output: a
# diverging run (exit 3) writes nothing and names its scenario file, a failed write cleans up
# after itself, and SIGTERM or SIGHUP at any moment leaves either nothing or complete files
# and exits with 128 + the signal's number.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
vehicle="$src/data/vehicles/sprite200.toml"
no_partial() { [[ -z "$(find "$tmp" -name '*.partial')" ]] || fail "$1: left $(find "$tmp" -name '*.partial')"; }

# 1. A run that diverges: nose-up elevator from 79° pitch passes the 85° bound within a second.
sed -E -e "s#^vehicle *=.*#vehicle = \"$vehicle\"#" -e 's/^duration_s *=.*/duration_s = 20.0/' \
  -e 's/^u_r_mps *=.*/u_r_mps = 2.5\ntheta_deg = 79.0/' \
  -e '/^\[depth\]/,$ s/^fixed_fin_deg *=.*/fixed_fin_deg = 30.0/' \
  "$src/data/scenarios/turning.toml" >"$tmp/diverge.toml"
rc=0; err=$("$bin" run "$tmp/diverge.toml" --out "$tmp/out_diverge" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 3 ]] || fail "diverging run: exit $rc, expected 3: $err"
grep -q "theta" <<<"$err" && grep -q "t = " <<<"$err" || fail "diverging run: message $err"
grep -qF "error: $tmp/diverge.toml: simulation stopped at t = " <<<"$err" ||
  fail "diverging run: the message does not name the scenario file: $err"
[[ ! -e "$tmp/out_diverge" ]] || fail "diverging run wrote $(ls -A "$tmp/out_diverge")"
no_partial "diverging run"

# 2. Writes that fail: the output folder is a file; trace.csv is a folder.
sed -E -e "s#^vehicle *=.*#vehicle = \"$vehicle\"#" -e 's/^duration_s *=.*/duration_s = 20.0/' \
  "$src/data/scenarios/case1.toml" >"$tmp/short.toml"
echo "not a folder" >"$tmp/out_file"
rc=0; "$bin" run "$tmp/short.toml" --out "$tmp/out_file" >/dev/null 2>&1 || rc=$?
[[ $rc -ne 0 ]] || fail "run into a file succeeded"
[[ "$(cat "$tmp/out_file")" == "not a folder" ]] || fail "the file in the way was changed"
mkdir -p "$tmp/out_blocked/trace.csv"
rc=0; "$bin" run "$tmp/short.toml" --out "$tmp/out_blocked" >/dev/null 2>&1 || rc=$?
[[ $rc -ne 0 ]] || fail "run with trace.csv a folder succeeded"
no_partial "failed writes"

# 3. Signals at every stage of a run long enough to hit each (simulate, format, write).
sed -E -e "s#^vehicle *=.*#vehicle = \"$vehicle\"#" -e 's/^duration_s *=.*/duration_s = 200.0/' \
  "$src/data/scenarios/case1.toml" >"$tmp/long.toml"
start=$(date +%s%N)
"$bin" run "$tmp/long.toml" --out "$tmp/out_full" >/dev/null || fail "full run exited $?"
full_ms=$((($(date +%s%N) - start) / 1000000))
rows=$(wc -l <"$tmp/out_full/trace.csv")
[[ $rows -eq 20002 ]] || fail "full run: $rows lines"
killed=0
expect_status() {  # rc signal what: 0 (the run had finished) or 128 + the signal's number
  local expected=$((128 + $(kill -l "$2")))
  [[ $1 -eq 0 || $1 -eq $expected ]] || fail "$3: exit $1, expected $expected (or 0)"
  [[ $1 -ne 0 ]] && killed=$((killed + 1))
  return 0
}
check_outputs() {  # out what: whatever is there is whole (both files, all rows, valid JSON)
  no_partial "$2"
  [[ -e "$1" ]] || return 0
  [[ -f "$1/trace.csv" && -f "$1/summary.json" ]] || fail "$2: incomplete outputs: $(ls -A "$1")"
  cmp -s "$1/trace.csv" "$tmp/out_full/trace.csv" || fail "$2: trace.csv differs from a full run"
  python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$1/summary.json" ||
    fail "$2: summary.json is not valid JSON"
}
# At fixed fractions of a run (simulating, formatting, writing)...
for probe in TERM:10 TERM:85 HUP:95; do
  signal=${probe%:*} percent=${probe#*:} out="$tmp/out_${probe/:/_}"
  "$bin" run "$tmp/long.toml" --out "$out" >/dev/null 2>&1 &
  pid=$!
  sleep "$(awk -v ms="$full_ms" -v p="$percent" 'BEGIN { printf "%.3f", ms * p / 100000 }')"
  kill -"$signal" "$pid" 2>/dev/null || true
  rc=0; wait "$pid" || rc=$?
  expect_status "$rc" "$signal" "SIG$signal at $percent %"
  check_outputs "$out" "SIG$signal at $percent %"
done
# ...and while a file is being written: the signal goes out the moment a temporary file shows.
for signal in TERM HUP; do
  out="$tmp/out_writing_$signal"
  "$bin" run "$tmp/long.toml" --out "$out" >/dev/null 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    if compgen -G "$out/*.partial" >/dev/null; then kill -"$signal" "$pid"; break; fi
  done
  rc=0; wait "$pid" || rc=$?
  expect_status "$rc" "$signal" "SIG$signal while writing"
  check_outputs "$out" "SIG$signal while writing"
done
[[ $killed -gt 0 ]] || fail "no run was interrupted (full run took $full_ms ms)"
echo "ok ($killed runs interrupted; a full run takes $full_ms ms)"
