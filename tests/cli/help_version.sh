#!/usr/bin/env bash
# `auvsim --help` and `--version` succeed; a missing or unknown subcommand or option is bad
# input (exit status 2).
set -euo pipefail
bin="$1"
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$bin" --help) || fail "--help exited $?"
for sub in run turn validate reproduce plot; do
  grep -q "$sub" <<<"$out" || fail "--help does not list '$sub'"
done
for sub in run turn validate; do
  "$bin" "$sub" --help >/dev/null || fail "$sub --help exited $?"
done

version=$("$bin" --version) || fail "--version exited $?"
[[ "$version" =~ ^auvsim\ [0-9]+\.[0-9]+\.[0-9]+ ]] || fail "--version printed '$version'"

rc=0; "$bin" >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "no subcommand: exit $rc, expected 2"
rc=0; "$bin" frobnicate >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "unknown subcommand: exit $rc, expected 2"
rc=0; "$bin" run --no-such-option x.toml >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "unknown option: exit $rc, expected 2"
rc=0; "$bin" run >/dev/null 2>&1 || rc=$?
[[ $rc -eq 2 ]] || fail "run without a scenario: exit $rc, expected 2"
echo "ok"
