#!/usr/bin/env bash
# Inputs that would run but mean nothing, or could not be served, are refused up front with
# exit status 2, naming the key and value the user wrote (docs/campaign-format.md, docs/cli.md):
#  - a varied seed must be a whole number in range (no continuous distribution, no 1.2 or −1 in
#    a list, no fractional or overflowing sequence step), and only set;
#  - sizes that cannot be served: samples × arms over the limit, --threads over the limit;
#  - parameters the scenario does not use (a random current's σ on a constant current, a
#    fixed fin command for a controller that is not "fixed"), in files, --set and campaigns;
#  - a change of model by --set that leaves the new model's parameters unset.
# Usage: meaningless_input.sh AUVSIM SOURCE_DIR
set -euo pipefail
auvsim=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() {
  echo "FAIL: $*"
  exit 1
}
# refused WORDS COMMAND...: the command exits 2 and says WORDS.
refused() {
  local words=$1
  shift
  set +e
  out=$("$@" 2>&1)
  status=$?
  set -e
  [ "$status" -eq 2 ] && grep -qF -- "$words" <<<"$out" ||
    fail "$*: status $status (expected 2), no '$words' in: $out"
}

# A campaign file varying the seed by the given [[vary]] lines.
campaign() {
  cat >c.toml <<EOF
name = "seeds"
scenario = "$src/data/scenarios/case4.toml"
samples = ${SAMPLES:-3}
seed = 1
[[arms]]
name = "bc"
controller = "bc"
[[arms]]
name = "smc"
controller = "smc"
[[vary]]
parameter = "${PARAMETER:-seed}"
$1
EOF
}

# Seeds are whole numbers in [0, 2^53].
campaign $'distribution = "uniform"\nmin = 0\nmax = 10'
refused "key 'vary[0].distribution': 'seed' takes whole numbers" "$auvsim" validate c.toml
campaign $'distribution = "list"\nvalues = [1, 1.2]'
refused "key 'vary[0].values': 'seed' takes whole numbers in [0, 9007199254740992]; values[1] is 1.2" \
  "$auvsim" validate c.toml
campaign $'distribution = "choice"\nvalues = [-1, 2]'
refused "values[0] is -1" "$auvsim" campaign run c.toml --store s.sqlite --quiet
campaign $'distribution = "sequence"\nstart = 1\nstep = 1e30'
refused "key 'vary[0].step'" "$auvsim" validate c.toml
campaign $'distribution = "sequence"\nstart = 0.5\nstep = 1'
refused "key 'vary[0].start'" "$auvsim" validate c.toml
campaign $'distribution = "sequence"\nstart = 1\nstep = 0.5'
refused "so the step is one too; got 0.5" "$auvsim" validate c.toml
campaign $'mode = "offset"\ndistribution = "list"\nvalues = [1, 2]'
refused "key 'vary[0].mode'" "$auvsim" validate c.toml
[ ! -e s.sqlite ] || fail "a refused campaign made a store"
campaign $'distribution = "sequence"\nstart = 1\nstep = 1'
"$auvsim" validate c.toml >/dev/null || fail "a whole-number sequence of seeds was refused"

# Sizes that cannot be served.
SAMPLES=1000000000000 campaign $'distribution = "sequence"\nstart = 1\nstep = 1'
refused "key 'samples': must be at most 5000000 with 2 arms" "$auvsim" validate c.toml
campaign $'distribution = "sequence"\nstart = 1\nstep = 1'
refused "key '--threads': must be at most 1024" "$auvsim" campaign run c.toml --store s.sqlite \
  --threads 100000 --quiet
[ ! -e s.sqlite ] || fail "a refused --threads made a store"

# Parameters the scenario does not use, through --set and in a campaign.
case1=$src/data/scenarios/case1.toml
case2=$src/data/scenarios/case2.toml
case3=$src/data/scenarios/case3.toml
refused "current.speed_std_mps is not used by current model 'constant'" \
  "$auvsim" run "$case2" --set current.speed_std_mps=0.1 --out o
refused "the changed choices read current.speed_std_mps, current.correlation_time_s, which neither" \
  "$auvsim" run "$case3" --set current.model=random_speed --out o
refused "the changed choices read depth.fixed_fin_deg" \
  "$auvsim" run "$case1" --set depth.controller=fixed --out o
refused "depth.fixed_fin_deg is the fin command of controller \"fixed\", but depth.controller is 'bismc'" \
  "$auvsim" run "$case1" --set depth.fixed_fin_deg=5 --out o
refused "nothing in this run reads heading.gains.smc.c1: heading.controller is 'bismc'" \
  "$auvsim" run "$case1" --set heading.gains.smc.c1=2 --out o
[ ! -e o ] || fail "a refused --set wrote outputs"
# The same changes, given whole, run.
"$auvsim" run "$case3" --set current.model=random_speed --set current.speed_std_mps=0.05 \
  --set current.correlation_time_s=20 --out o >/dev/null || fail "a whole change of current model was refused"
grep -q '"random_speed"' o/summary.json || fail "summary does not name the current set"
"$auvsim" run "$case1" --set depth.controller=fixed --set depth.fixed_fin_deg=-1 \
  --set heading.controller=smc --set heading.gains.smc.c1=2 --out o2 >/dev/null ||
  fail "a fixed fin with its command, and gains of the chosen family, were refused"
cat >v.toml <<EOF
name = "unused"
scenario = "$case2"
samples = 3
[[arms]]
name = "bc"
controller = "bc"
[[vary]]
parameter = "current.speed_std_mps"
distribution = "uniform"
min = 0
max = 0.1
EOF
refused "key 'vary[0].parameter': 'current.speed_std_mps' is not used by current model 'constant'" \
  "$auvsim" validate v.toml
sed -i 's/current.speed_std_mps/depth.fixed_fin_deg/' v.toml
refused "'depth.fixed_fin_deg' is the fin command of controller" "$auvsim" validate v.toml

# Messages name the key and value the user wrote, not a value derived from it.
remus=$src/data/scenarios/remus100/case1.toml
refused "propulsion.thrust_N: must be a finite number ≥ 0 N (got -20)" \
  "$auvsim" run "$remus" --set vehicle.propulsion.thrust_N=-20 --out o
refused "'propulsion.rpm=-5': the autopilot's 5-DOF view of the vehicle is invalid" \
  "$auvsim" run "$remus" --set propulsion.rpm=-5 --out o

echo "meaningless input: ok"
