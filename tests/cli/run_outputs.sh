#!/usr/bin/env bash
# `auvsim run` on a good scenario writes trace.csv with exactly the columns documented in
# docs/output-format.md and duration/log_period + 1 rows, and a valid summary.json.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# Case 2 (a current, both controllers) shortened to 20 s.
make_case() {  # name log_period
  sed -E -e "s#^vehicle *=.*#vehicle = \"$src/data/vehicles/sprite200.toml\"#" \
    -e 's/^duration_s *=.*/duration_s = 20.0/' -e "s/^log_period_s *=.*/log_period_s = $2/" \
    -e 's/^start_s *=.*/start_s = 5.0/' \
    "$src/data/scenarios/case2.toml" >"$tmp/$1.toml"
}

# The documented columns: the backticked names in the first cell of the trace.csv table (but
# the 6-DOF plant's roll columns, checked at the end).
expected=$(python3 - "$src/docs/output-format.md" <<'PY'
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
section = text.split("## `auvsim run", 1)[1].split("DIR/summary.json", 1)[0]
names = []
for line in section.splitlines():
    if line.startswith("| `") and "only where the plant is a 6-DOF" not in line:
        names += re.findall(r"`([^`]+)`", line.split("|")[1])
print(",".join(names))
PY
)
[[ $(tr ',' '\n' <<<"$expected" | wc -l) -ge 20 ]] || fail "could not read the columns from the docs: $expected"

check_run() {  # name log_period expected_rows
  local name="$1" out="$tmp/out_$1"
  make_case "$name" "$2"
  "$bin" run "$tmp/$name.toml" --out "$out" >"$tmp/$name.stdout" || fail "run $name exited $?"
  [[ -f "$out/trace.csv" && -f "$out/summary.json" ]] || fail "$name: missing outputs: $(ls -A "$out")"
  local header; header=$(head -n1 "$out/trace.csv")
  [[ "$header" == "$expected" ]] || fail "$name: header
  got      $header
  expected $expected"
  local rows; rows=$(($(wc -l <"$out/trace.csv") - 1))
  [[ $rows -eq $3 ]] || fail "$name: $rows rows, expected $3"
  # Every row has every column; time runs from 0 to the duration in log-period steps.
  python3 - "$out/trace.csv" "$2" <<'PY' || fail "$name: bad rows"
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
width, period = len(rows[0]), float(sys.argv[2])
for k, row in enumerate(rows[1:]):
    assert len(row) == width, f"row {k + 1} has {len(row)} columns"
    assert abs(float(row[0]) - k * period) < 1e-6, f"row {k + 1} at t = {row[0]}"
assert abs(float(rows[-1][0]) - 20.0) < 1e-9
PY
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
assert s["scenario"] == "case2", s["scenario"]
for axis in ("heading", "depth"):
    for metric in ("IAE", "AVE", "ITAE", "ASSE"):
        assert isinstance(s["metrics"][axis][metric], (int, float)), (axis, metric)
assert "fins" in s["metrics"]' "$out/summary.json" || fail "$name: summary.json is not valid"
  grep -q "wrote" "$tmp/$name.stdout" || fail "$name: no report on stdout"
  [[ -z "$(find "$out" -name '*.partial')" ]] || fail "$name: left a .partial file"
  [[ $(ls -A "$out" | wc -l) -eq 2 ]] || fail "$name: unexpected files: $(ls -A "$out")"
}

check_run every_tick 0.01 2001  # 20 s / 0.01 s + 1
check_run coarse 0.1 201        # 20 s / 0.1 s + 1

# Running again into the same folder replaces the files whole.
"$bin" run "$tmp/coarse.toml" --out "$tmp/out_coarse" >/dev/null || fail "second run exited $?"
[[ $(($(wc -l <"$tmp/out_coarse/trace.csv") - 1)) -eq 201 ]] || fail "rerun changed the row count"

# A 6-DOF plant's trace also carries roll and roll rate (docs/output-format.md); a 5-DOF one not.
head -1 "$tmp/out_coarse/trace.csv" | grep -q "phi_deg" && fail "a 5-DOF trace has roll columns"
"$bin" run "$src/data/scenarios/remus100/case2.toml" --out "$tmp/out_6dof" >/dev/null ||
  fail "6-DOF run exited $?"
/usr/bin/python3 - "$tmp/out_6dof/trace.csv" <<'PY' || fail "6-DOF trace lacks roll"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
names = list(rows[0].keys())
assert names[names.index("current_speed_mps") + 1:][:2] == ["phi_deg", "p_degps"], names
assert max(abs(float(r["phi_deg"])) for r in rows) > 0.01, "the vehicle never rolled"
PY
echo "ok"
