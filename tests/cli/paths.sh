#!/usr/bin/env bash
# The shipped path-following scenarios run as a new user runs them: from another folder, by a
# relative path, with the law switched by --set; summary.json carries metrics.path and the
# trace the path columns. A path law without a path, or a path for the schedules, is refused
# (exit 2) naming the file, line and key.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/work" && cp -r "$src/data" "$tmp/project-data"
cd "$tmp/work"
line=../project-data/scenarios/paths/sprite200-line-cross-current.toml
for law in los ilos alos; do
  out=$("$bin" run "$line" --set guidance.law=$law --set timing.duration_s=120 \
    --out "out-$law" 2>&1) || fail "run $law exited $?: $out"
  grep -q "path     $law law, cross-track RMS" <<<"$out" || fail "no path line for $law: $out"
  head -1 "out-$law/trace.csv" | grep -q "cross_track_m,along_track_m,leg,path_angle_deg,vertical_track_m,crab_angle_deg" ||
    fail "trace of $law lacks the path columns"
  /usr/bin/python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
p = s["metrics"]["path"]
for key in ("cross_track_rms_m", "cross_track_mae_m", "cross_track_max_m", "waypoints_reached",
            "completion_time_s", "switch_times_s", "legs"):
    assert key in p, key
assert s["guidance"]["law"] == sys.argv[2], s["guidance"]
assert len(s["guidance"]["path"]["waypoints_m"]) == 2
assert p["completion_time_s"] is None  # 120 s is short of the line end
' "out-$law/summary.json" "$law" || fail "summary of $law"
done
[[ $(grep -c . out-los/trace.csv) -gt 100 ]] || fail "short trace"

# Any run folders, overlaid, with their animation; one run by default into RUN/figures.
out=$("$bin" plot out-los out-ilos out-alos --out figs --animate 2>&1) || fail "plot exited $?: $out"
for name in plan cross_track crab heading_depth mission; do
  for ext in png svg; do [[ -s "figs/$name.$ext" ]] || fail "no figs/$name.$ext: $out"; done
done
[[ $(head -c 6 figs/plan.gif) == "GIF89a" ]] || fail "plan.gif is not a GIF"
"$bin" plot out-alos --only plan,crab >/dev/null || fail "one run folder"
[[ -s out-alos/figures/plan.png && -s out-alos/figures/crab.png ]] || fail "no out-alos/figures"
set +e
out=$("$bin" plot out-los out-alos 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] && grep -q "need --out" <<<"$out" || fail "several runs without --out: $rc $out"
# A run on schedules has no path: its plan and heading figures, the path figures skipped.
"$bin" run ../project-data/scenarios/case1.toml --set timing.duration_s=20 --out sched >/dev/null
out=$("$bin" plot sched 2>&1) || fail "plot of a schedule run: $out"
grep -q "cross_track: skipped, no run followed a path" <<<"$out" || fail "no skip note: $out"
[[ -s sched/figures/plan.png && -s sched/figures/heading_depth.png && ! -e sched/figures/crab.png ]] ||
  fail "schedule run figures"

# The schedules do not follow a path: refused at the path's line.
set +e
out=$("$bin" run "$line" --set guidance.law=schedule --out bad 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] || fail "schedule with a path exited $rc: $out"
grep -q "guidance.path" <<<"$out" || fail "no key in: $out"
[[ ! -e bad ]] || fail "a refused run wrote output"
# A path law on a scenario without a path.
set +e
out=$("$bin" run ../project-data/scenarios/case1.toml --set guidance.law=alos --out bad 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] || fail "alos without a path exited $rc: $out"
grep -q "give \[guidance.path\]" <<<"$out" || fail "no hint in: $out"
# A path key while the schedules run.
set +e
out=$("$bin" run ../project-data/scenarios/case1.toml --set guidance.path.acceptance_radius_m=3 --out bad 2>&1); rc=$?
set -e
[[ $rc -eq 2 ]] || fail "path key under the schedules exited $rc: $out"
grep -q "path-following laws only" <<<"$out" || fail "no reason in: $out"
# A path campaign is bit-identical on 1 and 2 threads and after kill -9 and resume; its
# store has the path metrics.
# (4 samples x 12 arms, each run cut to 200 s by a variation, so that the sanitizer build
# runs it in seconds.)
sed -e 's/^samples = .*/samples = 4/' -e 's#^scenario = .*#scenario = "../project-data/scenarios/paths/sprite200-lawnmower-current.toml"#' \
  ../project-data/campaigns/paths-currents.toml >campaign.toml
printf '\n[[vary]]\nparameter = "timing.duration_s"\ndistribution = "list"\nvalues = [200.0]\n' >>campaign.toml
"$bin" campaign run campaign.toml --store one.sqlite --threads 1 --quiet || fail "campaign, 1 thread"
"$bin" campaign run campaign.toml --store two.sqlite --threads 2 --quiet || fail "campaign, 2 threads"
"$bin" campaign export one.sqlite --out one.csv && "$bin" campaign export two.sqlite --out two.csv
cmp -s one.csv two.csv || fail "1 and 2 threads differ: $(diff one.csv two.csv | head -3)"
head -1 one.csv | grep -q "path_cross_track_RMS,path_cross_track_max,path_vertical_RMS,path_completion_time" ||
  fail "no path metrics in the export: $(head -1 one.csv)"
[[ $(grep -c ",ok," one.csv) -eq 48 ]] || fail "expected 48 finished runs (4 samples x 12 arms)"
for delay in 0.3 0.8; do
  "$bin" campaign run campaign.toml --store killed.sqlite --threads 2 --quiet &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
done
"$bin" campaign run campaign.toml --store killed.sqlite --threads 1 --quiet || fail "resume"
"$bin" campaign export killed.sqlite --out killed.csv
cmp -s one.csv killed.csv || fail "killed and resumed differs: $(diff one.csv killed.csv | head -3)"
"$bin" campaign report one.sqlite --out report >/dev/null || fail "report"
grep -q "current.heading_deg (°, R)" report/report.md || fail "the direction's sensitivity is not circular"
echo "paths: ok"
