#!/usr/bin/env bash
# Installs the built project into a temporary prefix and builds examples/ against it with
# find_package(auvsim), then runs the examples (the campaign one through auvsim::campaign). Usage: check.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
test -f "$work/prefix/lib/cmake/auvsim/auvsimConfig.cmake"
test -f "$work/prefix/include/auvsim/control/autopilot.hpp"
cmake -S "$source/examples" -B "$work/examples" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release -DAUVSIM_EXAMPLE_DATA_DIR="$source/data" >/dev/null
cmake --build "$work/examples" -j2 >/dev/null
"$work/examples/example_embed_controller"
"$work/examples/example_run_case" "$source/data/scenarios/case1.toml" bc
test -f "$work/prefix/include/auvsim/campaign/campaign.hpp"
"$work/examples/example_campaign_in_code" "$source/data/scenarios/case2.toml" >/dev/null
# The Python package, where the build has it, imports from the prefix and runs.
if [ -f "$build/python/auvsim/__init__.py" ]; then
  init=$(find "$work/prefix" -path '*/dist-packages/auvsim/__init__.py' | head -1)
  test -n "$init"
  site=$(dirname "$(dirname "$init")")
  (cd "$work" && PYTHONPATH="$site" /usr/bin/python3 -c "
import auvsim
assert auvsim.__file__.startswith('$site'), auvsim.__file__
s = auvsim.load_scenario('$source/data/scenarios/case1.toml')
s.set('timing.duration_s', 5.0)
assert auvsim.simulate(s).trace.rows == 501")
fi
echo "examples built against the installed auvsim in $work/prefix and ran"
