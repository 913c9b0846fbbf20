#!/usr/bin/env bash
# `auvsim validate` accepts every shipped scenario and vehicle file, from any working folder.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp"  # paths inside scenarios are relative to the file, not to the working folder

count=0
for file in "$src"/data/scenarios/*.toml "$src"/data/vehicles/*.toml; do
  out=$("$bin" validate "$file" 2>&1) || fail "validate $file exited $?: $out"
  grep -q "valid" <<<"$out" || fail "validate $file printed: $out"
  count=$((count + 1))
done
[[ $count -ge 7 ]] || fail "only $count shipped files found"
out=$("$bin" validate "$src/data/scenarios/case1.toml")
grep -q "valid scenario 'case1'" <<<"$out" || fail "case1 not reported as a scenario: $out"
out=$("$bin" validate "$src/data/vehicles/sprite200.toml")
grep -q "valid vehicle" <<<"$out" || fail "sprite200 not reported as a vehicle: $out"
[[ -z "$(ls -A "$tmp")" ]] || fail "validate wrote files: $(ls -A "$tmp")"
echo "ok ($count files)"
