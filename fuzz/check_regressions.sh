#!/usr/bin/env bash
# Every file in the regressions folder is bad input: `auvsim validate` exits 2 (not a crash, not
# an internal error) and its message contains the text after "# expect: " on the file's first line.
set -euo pipefail
bin="$1"; dir="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
count=0
for file in "$dir"/*.toml; do
  expect=$(head -n1 "$file" | sed -n 's/^# expect: //p')
  [[ -n "$expect" ]] || fail "$file: the first line must be '# expect: TEXT'"
  rc=0
  err=$("$bin" validate "$file" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "$file: exit $rc, expected 2: $err"
  grep -qF -- "$expect" <<<"$err" || fail "$file: no '$expect' in: $err"
  count=$((count + 1))
done
[[ $count -gt 0 ]] || fail "no regression inputs in $dir"
echo "$count regression inputs rejected as bad input"
