#!/usr/bin/env bash
# `auvsim --help` and `--version` succeed; a missing or unknown subcommand or option is bad
# input (exit status 2), reported like a file error and with a "did you mean".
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

# expect_bad TEXT ARGS...: exit status 2, and stderr (one line, in the house format of file
# errors, "error: command line: ...") contains TEXT.
expect_bad() {
  local text="$1"; shift
  local rc=0 err
  err=$("$bin" "$@" 2>&1 >/dev/null) || rc=$?
  [[ $rc -eq 2 ]] || fail "'$*': exit $rc, expected 2: $err"
  [[ $(wc -l <<<"$err") -eq 1 ]] || fail "'$*': more than one line: $err"
  grep -qF -- "error: command line: " <<<"$err" || fail "'$*': not in the house format: $err"
  grep -qF -- "$text" <<<"$err" || fail "'$*': no \"$text\" in: $err"
}
commands="valid: run, turn, manoeuvre, validate, reproduce, calibrate, plot, campaign"
expect_bad "give a command: run, turn, manoeuvre, validate, reproduce, calibrate, plot, campaign"
# An unknown command is named; a near one is suggested (a swap or two edits away).
expect_bad "unknown command 'frobnicate'; $commands" frobnicate
expect_bad "unknown command 'reprodcue'; did you mean 'reproduce'?" reprodcue --out x
expect_bad "unknown command 'rnu'; did you mean 'run'?" rnu x.toml
expect_bad "unknown command 'calbrte'; did you mean 'calibrate'?" calbrte
expect_bad "unknown command 'valdate'; did you mean 'validate'?" valdate x.toml
# An unknown option is named with the command it was given to, and a near one suggested.
expect_bad "key '--no-such-option': unknown option of 'auvsim run'; valid: --help, --vehicle, --set, --out" \
  run --no-such-option x.toml
expect_bad "key '--otu': unknown option of 'auvsim run'; did you mean '--out'?" run x.toml --otu d
expect_bad "key '--rudr': unknown option of 'auvsim turn'; did you mean '--rudder'?" turn --rudr=10
expect_bad "unexpected argument 'b.toml' for 'auvsim run'" run a.toml b.toml
expect_bad "'auvsim run --help' lists its arguments" run
echo "ok"
