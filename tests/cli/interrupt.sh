#!/usr/bin/env bash
# An interrupted command ends cleanly: `auvsim reproduce` (runs on worker threads, each writing
# its own outputs) stopped by SIGTERM at a random moment leaves no `.partial` file, no trace
# without its summary and no truncated file, exits with 143 and says it was interrupted;
# SIGINT gives 130. The same for `auvsim turn`, which writes its files as one group, and for
# `auvsim plot`, whose figure tool (a child process) is stopped with its temporary files removed.
set -euo pipefail
bin="$1"; src="$2"
fail() { echo "FAIL: $*" >&2; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

check_outputs() {  # out what: whatever is there is whole
  [[ -z "$(find "$tmp" -name '*.partial')" ]] || fail "$2: left $(find "$tmp" -name '*.partial')"
  [[ -e "$1" ]] || return 0
  /usr/bin/python3 - "$1" <<'PY' || fail "$2: outputs not whole"
import json, pathlib, sys
out = pathlib.Path(sys.argv[1])
for name, other in (("trace.csv", "summary.json"), ("summary.json", "trace.csv")):
    for path in out.rglob(name):
        assert (path.parent / other).is_file(), f"{path} without its {other}"
for path in out.rglob("*.json"):
    json.load(open(path))
for path in out.rglob("*.csv"):
    text = path.read_text()
    assert text.endswith("\n") and len({line.count(",") for line in text.splitlines()}) == 1, path
PY
}

# wait_until_ready PID SIGNAL: waits (at most 30 s) until the process blocks SIGNAL, which
# main() does before anything else it starts (a signal that arrives before that kills the
# process silently, however slow its start-up: a sanitizer build takes longest), or has ended.
wait_until_ready() {
  local pid="$1" number mask
  number=$(kill -l "$2")
  for ((k = 0; k < 3000; ++k)); do
    mask=$(sed -n 's/^SigBlk:[[:space:]]*//p' "/proc/$pid/status" 2>/dev/null) || return 0
    [[ -n "$mask" ]] || return 0
    (( (16#$mask >> (number - 1)) & 1 )) && return 0
    sleep 0.01
  done
  fail "pid $pid never blocked SIG$2"
}

# interrupt SIGNAL STATUS DELAY_S OUT ARGS...: starts `auvsim ARGS` in the background, sends
# SIGNAL DELAY_S after it is ready for it and expects STATUS and the message, or a run that had
# already finished.
interrupt() {
  local signal="$1" status="$2" delay="$3" out="$4"; shift 4
  local pid rc=0
  set -m  # job control: a background job does not start with SIGINT ignored
  "$bin" "$@" >/dev/null 2>"$tmp/stderr" &
  pid=$!
  set +m
  wait_until_ready "$pid" "$signal"
  sleep "$delay"
  kill -"$signal" "$pid" 2>/dev/null || true
  wait "$pid" || rc=$?
  check_outputs "$out" "SIG$signal after $delay s"
  if [[ $rc -eq 0 ]]; then
    finished=$((finished + 1))
    return 0
  fi
  [[ $rc -eq $status ]] || fail "SIG$signal after $delay s: exit $rc, expected $status: $(cat "$tmp/stderr")"
  grep -qF "interrupted by SIG$signal" "$tmp/stderr" ||
    fail "SIG$signal after $delay s: no message: $(cat "$tmp/stderr")"
  interrupted=$((interrupted + 1))
}

finished=0 interrupted=0
reproduce() {  # out: the arguments of a reproduction into `out` that touches nothing else
  echo reproduce --no-plots --out "$1" --report "$1/reproduction.md" --scenarios "$src/data/scenarios"
}
for k in 1 2 3 4; do
  delay=$(awk -v r="$RANDOM" 'BEGIN { printf "%.2f", 0.05 + 0.4 * r / 32767 }')
  # shellcheck disable=SC2046  # the words of the reproduce arguments (no spaces in $tmp)
  interrupt TERM 143 "$delay" "$tmp/term_$k" $(reproduce "$tmp/term_$k")
done
# shellcheck disable=SC2046
interrupt INT 130 0.3 "$tmp/int" $(reproduce "$tmp/int")
# 0.04 s after it is ready: during the turning runs.
interrupt TERM 143 0.04 "$tmp/turn" turn --out "$tmp/turn"
if [[ -d "$tmp/turn" ]]; then  # the turning traces and their summary come together
  [[ $(find "$tmp/turn" -name 'turn_*deg.csv' | wc -l) -eq 3 && -f "$tmp/turn/turn_summary.json" ]] ||
    fail "turn: incomplete outputs: $(ls -A "$tmp/turn")"
fi
# The figure tool, a child process: SIGTERM while it writes a figure leaves no temporary file.
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  /usr/bin/python3 "$src/tests/python/make_fixture.py" "$tmp/fixture" --duration 40 --dt 0.5 >/dev/null
  "$bin" plot "$tmp/fixture" >/dev/null 2>"$tmp/stderr" &
  pid=$!
  for ((k = 0; k < 3000; ++k)); do  # until it writes its first figure (at most 30 s)
    compgen -G "$tmp/fixture/figures/.*.tmp" >/dev/null && break
    sleep 0.01
  done
  kill -TERM "$pid"
  rc=0; wait "$pid" || rc=$?
  [[ $rc -eq 143 ]] || fail "plot: exit $rc, expected 143: $(cat "$tmp/stderr")"
  grep -qF "interrupted by SIGTERM" "$tmp/stderr" || fail "plot: no message: $(cat "$tmp/stderr")"
  [[ -z "$(find "$tmp/fixture" -name '*.tmp')" ]] || fail "plot: left $(find "$tmp/fixture" -name '*.tmp')"
fi
[[ $interrupted -ge 4 ]] || fail "only $interrupted of 6 commands were interrupted ($finished had finished)"
echo "ok ($interrupted interrupted, $finished finished first)"
