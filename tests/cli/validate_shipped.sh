#!/usr/bin/env bash
# `auvsim validate` accepts every shipped scenario, vehicle, profile, campaign and tuning file, from any working
# folder, and tells their kind from their tables (not from a text search).
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp"  # paths inside scenarios are relative to the file, not to the working folder

count=0
for file in "$src"/data/scenarios/*.toml "$src"/data/scenarios/remus100/*.toml "$src"/data/scenarios/paths/*.toml \
  "$src"/data/vehicles/*.toml "$src"/data/profiles/*.toml \
  "$src"/data/profiles/experiments/*.toml "$src"/data/campaigns/*.toml "$src"/data/tuning/*.toml; do
  out=$("$bin" validate "$file" 2>&1) || fail "validate $file exited $?: $out"
  grep -q "valid" <<<"$out" || fail "validate $file printed: $out"
  count=$((count + 1))
done
[[ $count -ge 16 ]] || fail "only $count shipped files found"
out=$("$bin" validate "$src/data/scenarios/case1.toml")
grep -q "valid scenario 'case1'" <<<"$out" || fail "case1 not reported as a scenario: $out"
out=$("$bin" validate "$src/data/vehicles/sprite200.toml")
grep -q "valid vehicle" <<<"$out" || fail "sprite200 not reported as a vehicle: $out"
out=$("$bin" validate "$src/data/profiles/calibrated.toml")
grep -q "valid profile 'calibrated'" <<<"$out" || fail "calibrated not reported as a profile: $out"
out=$("$bin" validate "$src/data/campaigns/currents.toml")
grep -q "valid campaign 'currents' (500 samples x 3 arms, 3 varied" <<<"$out" ||
  fail "currents not reported as a campaign: $out"
out=$("$bin" validate "$src/data/tuning/sprite200-case4-heading-bismc.toml")
grep -q "valid tuning 'sprite200-case4-heading-bismc' (4 variables, crs2" <<<"$out" ||
  fail "a shipped tuning not reported as a tuning: $out"

# The kind comes from the parsed structure: spacing inside a table header, dotted keys, and a
# comment that mentions [body] do not fool it; a declared kind wins.
sed 's/^\[body\]/[ body ]/' "$src/data/vehicles/sprite200.toml" > "$tmp/spaced.toml"
out=$("$bin" validate "$tmp/spaced.toml") || fail "spaced [ body ] refused: $out"
grep -q "valid vehicle" <<<"$out" || fail "spaced [ body ] not a vehicle: $out"
{ echo "# this scenario's vehicle has a [body] table"; cat "$src/data/scenarios/case1.toml"; } |
  sed "s|\.\./vehicles/|$src/data/vehicles/|" > "$tmp/commented.toml"
out=$("$bin" validate "$tmp/commented.toml") || fail "commented scenario refused: $out"
grep -q "valid scenario" <<<"$out" || fail "commented scenario not a scenario: $out"
{ echo 'kind = "profile"'; cat "$src/data/profiles/paper-literal.toml"; } > "$tmp/declared.toml"
out=$("$bin" validate "$tmp/declared.toml") || fail "declared profile refused: $out"
grep -q "valid profile" <<<"$out" || fail "declared kind ignored: $out"
echo 'kind = "vehicel"' > "$tmp/badkind.toml"
set +e
out=$("$bin" validate "$tmp/badkind.toml" 2>&1)
status=$?
set -e
[[ $status -eq 2 ]] || fail "unknown kind exited $status"
grep -q "did you mean 'vehicle'" <<<"$out" || fail "unknown kind message: $out"
rm -f "$tmp"/*.toml

[[ -z "$(ls -A "$tmp")" ]] || fail "validate wrote files: $(ls -A "$tmp")"
echo "ok ($count files)"
