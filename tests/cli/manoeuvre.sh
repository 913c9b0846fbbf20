#!/usr/bin/env bash
# `auvsim manoeuvre` runs the standard manoeuvres of the 6-DOF REMUS-100, prints the tables and
# writes manoeuvres.md, manoeuvres.json and one CSV per manoeuvre; bad input is exit 2 and
# writes nothing.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3

out=$("$bin" manoeuvre "$src/data/vehicles/remus100.toml" --conditions both --rudder 20 \
  --zigzag 20 --out "$tmp/m") || fail "manoeuvre exited $?"
for heading in "Straight-line stability" "reference conditions" "realistic conditions" \
  "Turning circles" "Zig-zags" "Depth change" "Spiral"; do
  grep -q "$heading" <<<"$out" || fail "no '$heading' in the output"
done
for c in reference realistic; do
  for f in turn_20deg.csv zigzag_20.csv vertical_zigzag_10.csv depth_change.csv spiral.csv; do
    [[ -s "$tmp/m/$c/$f" ]] || fail "no $c/$f"
  done
done
[[ "$(head -c 5 "$tmp/m/reference/turn_20deg.csv")" == "t_s,x" ]] || fail "turn CSV header"
$py - "$tmp/m/manoeuvres.json" <<'PY' || fail "manoeuvres.json is not as documented"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["straight_line_stability"]["vertical_with_pitch_hold"]["stable"] is True
for name in ("reference", "realistic"):
    c = s["conditions"][name]
    t = c["turning_circles"][0]
    # --rudder 20 is a starboard turn shown as +20 on every vehicle (the command line's
    # convention), though Prestero's REMUS-100 signs give it as δr = −20 in its own file.
    assert t["rudder_deg"] == 20 and t["steady_yaw_rate_degps"] > 0, t
    assert t["tactical_diameter_m"] > 0 and t["transfer_m"] > 0
    assert abs(t["circle_fit_radius_m"] - t["turning_radius_m"]) < 0.01 * t["turning_radius_m"]
    z = c["zigzags"][0]
    assert z["plane"] == "horizontal" and z["first_overshoot_deg"] > 0
    assert len(z["switch_times_s"]) >= 3
    assert c["depth_change"]["settling_time_s"] > 0
    assert len(c["spiral"]["points"]) == 45
# under the realistic conditions the turns are also flown holding depth with each controller
held = s["conditions"]["realistic"]["turning_circles_depth_held"]
assert [t["depth_controller"] for t in held] == ["bc", "smc", "bismc"], held
assert held[1]["largest_depth_deviation_m"] < 0.05, held[1]
assert "turning_circles_depth_held" not in s["conditions"]["reference"]
# and the horizontal zig-zags too, the rudder reversed on the autopilot's tick
zz = s["conditions"]["realistic"]["zigzags_depth_held"]
assert [z["depth_controller"] for z in zz] == ["bc", "smc", "bismc"], zz
assert all(len(z["switch_times_s"]) >= 3 and z["first_overshoot_deg"] > 0 for z in zz), zz
assert zz[1]["largest_depth_deviation_m"] < 0.05, zz[1]
assert s["depth_gains_file"] == ""
# and the spiral's sweep, in one Simulator run per controller
sp = s["conditions"]["realistic"]["spiral_depth_held"]
assert [x["depth_controller"] for x in sp] == ["bc", "smc", "bismc"], sp
assert len(sp[1]["points"]) == 45 and sp[1]["largest_depth_deviation_m"] < 0.05, sp[1]
# the realistic rudder acts at the servo limit, 13.6 degrees
t = s["conditions"]["realistic"]["turning_circles"][0]
assert abs(t["acting_rudder_deg"] - 13.6) < 1e-9, t
# and the spiral: a positive rudder turns to starboard (r > 0)
assert all(p["yaw_rate_degps"] > 0 for p in c["spiral"]["points"] if p["rudder_deg"] > 2), c["spiral"]
PY
[[ -z "$(find "$tmp/m" -name '*.partial')" ]] || fail "left a .partial file"

# The figures: one per manoeuvre and conditions, and the comparison of the two conditions.
/usr/bin/python3 "$src/tools/auvsim_manoeuvre_plot.py" "$tmp/m" --format png >/dev/null ||
  fail "auvsim_manoeuvre_plot.py exited $?"
for c in reference realistic; do
  for f in turning_circles zigzags vertical_zigzag depth_change spiral; do
    [[ -s "$tmp/m/figures/${f}_$c.png" ]] || fail "no figure ${f}_$c.png"
  done
done
[[ -s "$tmp/m/figures/turning_compare.png" ]] || fail "no turning_compare.png"
rc=0; /usr/bin/python3 "$src/tools/auvsim_manoeuvre_plot.py" "$tmp/missing" 2>/dev/null || rc=$?
[[ $rc -eq 2 ]] || fail "the figure tool exited $rc for a missing folder, expected 2"

# The default vehicle is the shipped REMUS-100.
out=$(cd "$src" && "$bin" manoeuvre --conditions reference --rudder 10 --zigzag 10 --out "$tmp/d") ||
  fail "manoeuvre with the default vehicle exited $?"
grep -q "REMUS-100" "$tmp/d/manoeuvres.md" || fail "default vehicle is not REMUS-100"

expect_bad() {  # expect_bad TEXT ARGS...: exit 2, TEXT in the message, nothing written
  local text="$1"; shift
  rc=0
  err=$("$bin" manoeuvre "$@" --out "$tmp/bad" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "manoeuvre $* exited $rc, expected 2: $err"
  grep -qF -- "$text" <<<"$err" || fail "manoeuvre $*: no '$text' in: $err"
  [[ ! -e "$tmp/bad" ]] || fail "manoeuvre $* wrote $tmp/bad"
}
# --set changes the vehicle, and the output says so.
"$bin" manoeuvre "$src/data/vehicles/remus100.toml" --conditions reference --rudder 20 --zigzag 20 \
  --set hydro.Y_vv=-131 --out "$tmp/s" >/dev/null || fail "manoeuvre --set exited $?"
grep -q "Changed from the file: hydro.Y_vv = -131" "$tmp/s/manoeuvres.md" || fail "--set not reported"
$py - "$tmp/m/manoeuvres.json" "$tmp/s/manoeuvres.json" <<'PY' || fail "--set changed nothing"
import json, sys
a, b = (json.load(open(p))["conditions"]["reference"]["turning_circles"][0] for p in sys.argv[1:])
assert b["turning_radius_m"] < 0.9 * a["turning_radius_m"], (a, b)
PY
# --depth-gains takes the depth gains of a scenario file (the REMUS-100 ones hold BISMC's depth).
"$bin" manoeuvre "$src/data/vehicles/remus100.toml" --conditions realistic --rudder 10 --zigzag 10 \
  --depth-gains "$src/data/scenarios/remus100/case1.toml" --out "$tmp/g" >/dev/null ||
  fail "manoeuvre --depth-gains exited $?"
grep -q "Depth gains of the manoeuvres holding depth: those of" "$tmp/g/manoeuvres.md" ||
  fail "--depth-gains not reported"
$py - "$tmp/g/manoeuvres.json" <<'PY' || fail "--depth-gains did not hold BISMC's depth"
import json, sys
c = json.load(open(sys.argv[1]))["conditions"]["realistic"]
for key in ("turning_circles_depth_held", "zigzags_depth_held", "spiral_depth_held"):
    bismc = [t for t in c[key] if t["depth_controller"] == "bismc"][0]
    assert bismc["largest_depth_deviation_m"] < 0.05, (key, bismc)
PY
expect_bad "no-such.toml" "$src/data/vehicles/remus100.toml" --depth-gains "$tmp/no-such.toml"
expect_bad "did you mean 'hydro.Y_vv'" "$src/data/vehicles/remus100.toml" --set hydro.Y_vw=1
# A diverging manoeuvre names the vehicle file and the manoeuvre, as run names its scenario.
rc=0
err=$("$bin" manoeuvre "$src/data/vehicles/remus100.toml" --conditions reference --rudder 10 \
  --zigzag 10 --set hydro.M_uw=500 --out "$tmp/diverged" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 3 ]] || fail "a diverging manoeuvre exited $rc, expected 3: $err"
grep -qF "remus100.toml (vertical 10/10 (stern planes, θ), reference conditions): simulation stopped" \
  <<<"$err" || fail "a diverging manoeuvre does not name the vehicle file and manoeuvre: $err"
[[ ! -e "$tmp/diverged" ]] || fail "a diverging manoeuvre wrote outputs"
expect_bad "10° is listed twice; list each angle once" --rudder 10,10
expect_bad "listed twice" --zigzag 20,20
expect_bad "a trace holds at most 4e+06 samples, so the finest step is 7.52e-05 s" --step 1e-9
expect_bad "must be symmetric" "$src/data/vehicles/remus100.toml" --set hydro.N_vdot=5
expect_bad "KEY=VALUE" "$src/data/vehicles/remus100.toml" --set hydro.Y_vv
expect_bad "--conditions" "$src/data/vehicles/remus100.toml" --conditions sometimes
expect_bad "--step" "$src/data/vehicles/remus100.toml" --step 0.003
expect_bad "--rudder" "$src/data/vehicles/remus100.toml" --rudder 10,x
expect_bad "dynamics" "$src/data/vehicles/sprite200.toml"
expect_bad "missing.toml" "$tmp/missing.toml"
# auvsim run --vehicle: a 6-DOF vehicle becomes the plant of a paper case, a 5-DOF one replaces
# the scenario's; a missing one is bad input.
sed -e "s#^vehicle = \"\.\./#vehicle = \"$src/data/#" -e 's/^duration_s = .*/duration_s = 40.0/' \
  "$src/data/scenarios/case1.toml" >"$tmp/case1.toml"
out=$("$bin" run "$tmp/case1.toml" --vehicle "$src/data/vehicles/remus100.toml" --out "$tmp/r6") ||
  fail "run --vehicle remus100 exited $?"
grep -q "6-DOF plant 'REMUS-100" <<<"$out" || fail "run did not name the 6-DOF plant: $out"
$py - "$tmp/r6/summary.json" <<'PY' || fail "the 6-DOF run's summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert "REMUS-100" in s["vehicle"], s["vehicle"]
assert s["metrics"]["heading"]["IAE"] > 0
PY
[[ $(wc -l <"$tmp/r6/trace.csv") -eq 4002 ]] || fail "the 6-DOF run's trace has $(wc -l <"$tmp/r6/trace.csv") lines"
"$bin" run "$tmp/case1.toml" --vehicle "$src/data/vehicles/sprite200-corrected.toml" \
  --out "$tmp/r5" >/dev/null || fail "run --vehicle sprite200-corrected exited $?"
rc=0; err=$("$bin" run "$tmp/case1.toml" --vehicle "$tmp/none.toml" --out "$tmp/rbad" 2>&1) || rc=$?
[[ $rc -eq 2 && $err == *none.toml* && ! -e "$tmp/rbad" ]] || fail "run --vehicle none.toml: rc $rc: $err"
echo "cli.manoeuvre: ok"
