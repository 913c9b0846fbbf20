#!/usr/bin/env bash
# Bad input: exit status 2, and stderr names file:line, the dotted key and what is valid.
# `auvsim run` on a bad file writes nothing.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
vehicle="$src/data/vehicles/sprite200.toml"

# A copy of case1 with the vehicle path made absolute; $1 = output name, then sed expressions.
make_case() {
  local name="$1"; shift
  sed -E "s#^vehicle *=.*#vehicle = \"$vehicle\"#" "$src/data/scenarios/case1.toml" >"$tmp/$name.toml"
  local expr
  for expr in "$@"; do sed -i -E "$expr" "$tmp/$name.toml"; done
}
line_of() { grep -n -m1 -- "$2" "$tmp/$1.toml" | cut -d: -f1; }

# expect_bad NAME KEY TEXT...: validate and run both exit 2 and name file:line and key.
expect_bad() {
  local name="$1" key="$2" needle="$3"; shift 3
  local file="$tmp/$name.toml" line err rc
  line=$(line_of "$name" "$needle")
  [[ -n "$line" ]] || fail "$name: '$needle' not in the file"
  for command in validate run; do
    rc=0
    if [[ $command == run ]]; then
      err=$("$bin" run "$file" --out "$tmp/out_$name" 2>&1 >/dev/null) || rc=$?
    else
      err=$("$bin" validate "$file" 2>&1 >/dev/null) || rc=$?
    fi
    [[ $rc -eq 2 ]] || fail "$command $name: exit $rc, expected 2: $err"
    grep -qF -- "$file:$line:" <<<"$err" || fail "$command $name: no '$file:$line:' in: $err"
    grep -qF -- "key '$key'" <<<"$err" || fail "$command $name: no key '$key' in: $err"
    local text
    for text in "$@"; do
      grep -qF -- "$text" <<<"$err" || fail "$command $name: no '$text' in: $err"
    done
  done
  [[ ! -e "$tmp/out_$name" ]] || fail "run $name left output: $(ls -A "$tmp/out_$name")"
}

make_case unknown 's/^duration_s *=/duraton_s =/'
expect_bad unknown timing.duraton_s "duraton_s" "did you mean 'duration_s'?"
make_case type 's/^seed *=.*/seed = "one"/'
expect_bad type seed "seed =" "expected an integer"
make_case step 's/^plant_step_s *=.*/plant_step_s = -0.01/'
expect_bad step timing.plant_step_s "plant_step_s" "must be a finite number > 0"
make_case servo 's/^plant_step_s *=.*/plant_step_s = 0.02/' 's/^control_period_s *=.*/control_period_s = 0.02/' \
  's/^log_period_s *=.*/log_period_s = 0.02/'
expect_bad servo timing.plant_step_s "plant_step_s" "servo.time_constant_s" "≤ 0.01 s"
make_case period 's/^plant_step_s *=.*/plant_step_s = 0.005/' 's/^log_period_s *=.*/log_period_s = 0.015/'
expect_bad period timing.log_period_s "log_period_s" "whole multiple of control_period_s"
make_case nan 's/^rpm *=.*/rpm = nan/'
expect_bad nan propulsion.rpm "rpm = nan" "finite"
make_case controller '0,/^controller *=/s/^controller *=.*/controller = "bimsc"/'
expect_bad controller heading.controller 'controller = "bimsc"' "did you mean 'bismc'?"
make_case times '0,/^times_s *=/s/^times_s *=.*/times_s = [0, 30, 20, 90]/'
expect_bad times heading.reference.times_s "times_s = \[0, 30, 20" "strictly increasing"
make_case lengths '0,/^values_deg *=/s/^values_deg *=.*/values_deg = [0, 20]/'
expect_bad lengths heading.reference.values_deg "values_deg" "as many entries as times_s"
make_case model 's/^model *=.*/model = "constnt"/'
expect_bad model current.model "model =" "did you mean 'constant'?"
make_case vehicle 's#^vehicle *=.*#vehicle = "no/such/vehicle.toml"#'
expect_bad vehicle vehicle "vehicle =" "no/such/vehicle.toml" "not found"

# A scenario without its vehicle is read as a scenario (its tables say so), not as a profile.
make_case novehicle '/^vehicle *=/d'
rc=0; err=$("$bin" validate "$tmp/novehicle.toml" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 2 ]] || fail "novehicle: exit $rc"
grep -qF "key 'vehicle': missing required key" <<<"$err" || fail "novehicle: $err"

# A TOML syntax error: file:line, no key.
make_case syntax 's/^seed *=.*/seed = = 1/'
line=$(line_of syntax "seed = = 1")
rc=0; err=$("$bin" run "$tmp/syntax.toml" --out "$tmp/out_syntax" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 2 ]] || fail "syntax: exit $rc"
grep -qF "$tmp/syntax.toml:$line:" <<<"$err" || fail "syntax: no file:line in: $err"
grep -qF "TOML syntax error" <<<"$err" || fail "syntax: $err"
[[ ! -e "$tmp/out_syntax" ]] || fail "run on a syntax error left output"

# A bad vehicle file named on the command line.
sed -E 's/^mass_kg *=.*/mass_kg = -11/' "$vehicle" >"$tmp/vehicle.toml"
line=$(grep -n -m1 "mass_kg" "$tmp/vehicle.toml" | cut -d: -f1)
rc=0; err=$("$bin" validate "$tmp/vehicle.toml" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 2 ]] || fail "bad vehicle: exit $rc"
grep -qF "$tmp/vehicle.toml:$line: key 'body.mass_kg'" <<<"$err" || fail "bad vehicle: $err"

# Missing files and folders.
rc=0; err=$("$bin" validate "$tmp/nope.toml" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 2 ]] || fail "missing file: exit $rc"
grep -qF "$tmp/nope.toml" <<<"$err" && grep -q "not found" <<<"$err" || fail "missing file: $err"
rc=0; err=$("$bin" run "$tmp/nope.toml" --out "$tmp/out_nope" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 2 ]] || fail "run missing file: exit $rc"
[[ ! -e "$tmp/out_nope" ]] || fail "run on a missing file left output"
mkdir "$tmp/folder.toml"
rc=0; err=$("$bin" validate "$tmp/folder.toml" 2>&1 >/dev/null) || rc=$?
[[ $rc -eq 2 ]] || fail "folder: exit $rc, expected 2: $err"

# Files that are there but cannot be read say so and why, never "TOML syntax error". These
# fail for root too: a path through a file, and a file whose every read fails.
echo "a file" >"$tmp/plain"
expect_unreadable() {  # path reason
  local rc=0 err
  err=$("$bin" validate "$1" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "unreadable $1: exit $rc, expected 2: $err"
  [[ "$err" == "error: $1: could not be read: $2" ]] || fail "unreadable $1: $err"
}
expect_unreadable "$tmp/plain/case.toml" "Not a directory"
expect_unreadable /proc/self/mem "Input/output error"
if [[ $(id -u) -ne 0 ]]; then  # root reads files whatever their mode
  cp "$tmp/unknown.toml" "$tmp/locked.toml"; chmod 000 "$tmp/locked.toml"
  expect_unreadable "$tmp/locked.toml" "Permission denied"
fi

# A bad file must not touch the outputs of an earlier good run either.
mkdir "$tmp/out_keep"; echo "old" >"$tmp/out_keep/trace.csv"
rc=0; "$bin" run "$tmp/unknown.toml" --out "$tmp/out_keep" >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "keep: exit $rc"
[[ "$(cat "$tmp/out_keep/trace.csv")" == old && $(ls -A "$tmp/out_keep" | wc -l) -eq 1 ]] ||
  fail "a bad run changed an existing output folder"
echo "ok"
