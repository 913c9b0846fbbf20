#!/usr/bin/env bash
# `auvsim turn --rudder 10,20,30` prints a table and writes turn_<angle>deg.csv and
# turn_summary.json; a bad --rudder list is bad input (exit 2) and writes nothing.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
sed -E -e "s#^vehicle *=.*#vehicle = \"$src/data/vehicles/sprite200.toml\"#" \
  -e 's/^duration_s *=.*/duration_s = 30.0/' "$src/data/scenarios/turning.toml" >"$tmp/turning.toml"

out=$("$bin" turn --rudder 10,20,30 --scenario "$tmp/turning.toml" --out "$tmp/turn") ||
  fail "turn exited $?"
for angle in 10 20 30; do
  grep -qE "^ *$angle\.0 +[0-9]" <<<"$out" || fail "no table row for $angle deg in:
$out"
  [[ -f "$tmp/turn/turn_${angle}deg.csv" ]] || fail "no turn_${angle}deg.csv"
  [[ $(head -c 7 "$tmp/turn/turn_${angle}deg.csv") == "time_s," ]] || fail "turn_${angle}deg.csv header"
done
grep -q "radius" <<<"$out" || fail "no table header in: $out"
grep -q "^wrote 3 traces and " <<<"$out" || fail "no count of the traces in: $out"
# One angle: counted in the singular.
out1=$("$bin" turn --rudder 10 --scenario "$tmp/turning.toml" --out "$tmp/turn1") || fail "turn 10"
grep -q "^wrote 1 trace and " <<<"$out1" || fail "'wrote 1 trace' expected in: $out1"
python3 -c 'import json, math, sys
s = json.load(open(sys.argv[1]))
runs = s["runs"]
assert [r["rudder_deg"] for r in runs] == [10, 20, 30], runs
for r in runs:
    for key in ("steady_turn_rate_degps", "turning_radius_m", "tactical_diameter_m", "advance_m",
                "transfer_m", "length_m"):
        assert key in r, key
    assert r["turning_radius_m"] > 0
# more rudder, a tighter turn
assert runs[0]["turning_radius_m"] > runs[1]["turning_radius_m"] > runs[2]["turning_radius_m"]
' "$tmp/turn/turn_summary.json" || fail "turn_summary.json is not as documented"
[[ -z "$(find "$tmp/turn" -name '*.partial')" ]] || fail "left a .partial file"
# The same trace columns as `auvsim run`.
"$bin" run "$tmp/turning.toml" --out "$tmp/run" >/dev/null || fail "run turning exited $?"
[[ "$(head -n1 "$tmp/run/trace.csv")" == "$(head -n1 "$tmp/turn/turn_10deg.csv")" ]] ||
  fail "turn CSV columns differ from trace.csv"

for bad in abc 10,,20 "" 10,abc 0 95 40 10,10 10,20,10.0000001; do
  rc=0
  err=$("$bin" turn --rudder "$bad" --scenario "$tmp/turning.toml" --out "$tmp/bad" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "--rudder '$bad': exit $rc, expected 2: $err"
  grep -qF -- "--rudder" <<<"$err" || fail "--rudder '$bad': the message does not name --rudder: $err"
  [[ ! -e "$tmp/bad" ]] || fail "--rudder '$bad' wrote output"
done
echo "ok"
