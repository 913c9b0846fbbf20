#!/usr/bin/env bash
# Memory does not grow with the duration of a run whose log is sparse: a 1e6 s run (1e6
# control ticks) logged every 1000 s completes under a 100 MB address-space cap. Kept at every
# tick, its records alone would take over 200 MB (about 216 bytes each), and its CSV as much
# again. The vehicle has a servo ten times slower than the Sprite 200's, which allows a 1 s
# step, so the run takes a second or two; the random current keeps its own grid of samples
# (8 bytes per sample_period_s, 8 MB here), drawn before the run.
set -euo pipefail
bin="$1"; src="$2"; sanitized="${3:-0}"
fail() { echo "FAIL: $*" >&2; exit 1; }
if [[ "$sanitized" == 1 ]]; then
  echo "skipped: a sanitized build reserves terabytes of address space"
  exit 77
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

sed -E 's/^time_constant_s *=.*/time_constant_s = 10.0/' "$src/data/vehicles/sprite200.toml" \
  >"$tmp/slow_servo.toml"
cat >"$tmp/long.toml" <<TOML
name = "long_sparse_log"
vehicle = "slow_servo.toml"
[timing]
plant_step_s = 1.0
control_period_s = 1.0
duration_s = 1e6
log_period_s = 1000.0
[propulsion]
rpm = 1200
[current]
model = "random_speed"
start_s = 0.0
speed_mps = 0.3
heading_deg = 45.0
elevation_deg = 0.0
heading_amplitude_deg = 10.0
elevation_amplitude_deg = 0.0
angular_frequency_radps = 0.2
speed_std_mps = 0.05
correlation_time_s = 10.0
sample_period_s = 1.0
[heading]
controller = "fixed"
fixed_fin_deg = 0.0
[heading.reference]
kind = "steps"
times_s = [0]
values_deg = [0]
[depth]
controller = "fixed"
fixed_fin_deg = 0.0
[depth.reference]
kind = "steps"
times_s = [0]
values_m = [0]
[metrics]
heading_window_s = [0, 1e6]
depth_window_s = [0, 1e6]
TOML

rc=0
(ulimit -v 100000 && exec "$bin" run "$tmp/long.toml" --out "$tmp/out") >"$tmp/stdout" 2>&1 || rc=$?
[[ $rc -eq 0 ]] || fail "exit $rc under a 100 MB cap: $(cat "$tmp/stdout")"
rows=$(($(wc -l <"$tmp/out/trace.csv") - 1))
[[ $rows -eq 1001 ]] || fail "$rows rows, expected 1001 (every 1000 s from 0 to 1e6 s)"
tail -n1 "$tmp/out/trace.csv" | grep -q '^1000000\.0000,' || fail "last row: $(tail -n1 "$tmp/out/trace.csv")"
echo "ok"
