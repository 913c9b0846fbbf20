#!/usr/bin/env bash
# `auvsim run --set KEY=VALUE` changes a scenario's settings by name (choices by their names,
# numbers in the files' units; vehicle.KEY goes to a 6-DOF plant), records them in
# summary.json, and refuses a bad change (exit 2, nothing written). A scenario file may name a
# 6-DOF vehicle itself (data/scenarios/remus100/).
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3

# A short copy of the paper's Case 1 (Sprite 200), changed on the command line.
sed -e "s#^vehicle = \"\.\./#vehicle = \"$src/data/#" -e 's/^duration_s = .*/duration_s = 60.0/' \
  "$src/data/scenarios/case1.toml" >"$tmp/case1.toml"
"$bin" run "$tmp/case1.toml" --out "$tmp/base" >/dev/null || fail "the unchanged run exited $?"
out=$("$bin" run "$tmp/case1.toml" --set heading.controller=smc --set depth.controller=bc \
  --set depth.gains.bc.k1=0.75 --set seed=7 --out "$tmp/changed") || fail "run --set exited $?"
grep -q "heading smc / depth bc" <<<"$out" || fail "the controllers were not changed: $out"
$py - "$tmp/changed/summary.json" "$tmp/base/summary.json" <<'PY' || fail "summary.json of a changed run"
import json, sys
s, base = (json.load(open(p)) for p in sys.argv[1:3])
assert s["changes"] == ["heading.controller=smc", "depth.controller=bc", "depth.gains.bc.k1=0.75",
                        "seed=7"], s["changes"]
assert "changes" not in base
assert s["heading_controller"] == "smc" and s["depth_controller"] == "bc"
assert s["depth_gains"]["k1"] == 0.75 and s["seed"] == 7
assert s["metrics"]["depth"]["IAE"] != base["metrics"]["depth"]["IAE"]
PY
# The same change written in the file gives the same run, bit for bit.
sed -e 's/^controller = "bismc"/controller = "bc"/' "$tmp/case1.toml" >"$tmp/case1-bc.toml"
printf '\n[depth.gains.bc]\nk1 = 0.75\n' >>"$tmp/case1-bc.toml"
"$bin" run "$tmp/case1-bc.toml" --out "$tmp/file" >/dev/null || fail "the bc file run exited $?"
"$bin" run "$tmp/case1.toml" --set heading.controller=bc --set depth.controller=bc \
  --set depth.gains.bc.k1=0.75 --out "$tmp/set" >/dev/null || fail "the bc --set run exited $?"
cmp -s "$tmp/file/trace.csv" "$tmp/set/trace.csv" || fail "--set and the file differ"

expect_bad() {  # expect_bad WORD ARGS...: exit 2, WORD in the message, nothing written
  local word="$1"; shift
  local rc=0 err
  err=$("$bin" run "$tmp/case1.toml" "$@" --out "$tmp/bad" 2>&1) || rc=$?
  [[ $rc -eq 2 ]] || fail "run $* exited $rc (expected 2): $err"
  [[ $err == *"$word"* ]] || fail "run $*: no '$word' in: $err"
  [[ ! -e "$tmp/bad" ]] || fail "run $* wrote $tmp/bad"
}
expect_bad "did you mean 'depth.controller'" --set depth.controler=bc
expect_bad "must be one of" --set depth.controller=pid
expect_bad "KEY=VALUE" --set depth.gains.bc.k1
expect_bad "finite number" --set depth.gains.bc.k1=fast
expect_bad "changed scenario is invalid" --set depth.gains.bismc.inner_k1=-1
expect_bad "changed scenario is invalid" --set timing.duration_s=0
expect_bad "did you mean 'vehicle.hydro.Y_vv'" --vehicle "$src/data/vehicles/remus100.toml" \
  --set vehicle.hydro.Y_vvv=-131
expect_bad "6-DOF vehicle is invalid" --vehicle "$src/data/vehicles/remus100.toml" \
  --set vehicle.body.mass_kg=-1

# A scenario that names REMUS-100 itself; vehicle.KEY then changes the plant.
remus="$src/data/scenarios/remus100/case1.toml"
out=$("$bin" run "$remus" --set timing.duration_s=40 --out "$tmp/r") || fail "REMUS case exited $?"
grep -q "6-DOF plant 'REMUS-100" <<<"$out" || fail "no 6-DOF plant named: $out"
"$bin" run "$remus" --set timing.duration_s=40 --set vehicle.hydro.Y_vv=-131 --out "$tmp/r131" \
  >/dev/null || fail "REMUS case with Y_vv = -131 exited $?"
cmp -s "$tmp/r/trace.csv" "$tmp/r131/trace.csv" && fail "vehicle.hydro.Y_vv did not reach the plant"
out=$("$bin" validate "$remus") || fail "validate $remus exited $?"
grep -q "6-DOF vehicle 'REMUS-100" <<<"$out" || fail "validate did not name the 6-DOF vehicle: $out"
echo "cli.run_set: ok"
