#!/usr/bin/env bash
# `auvsim campaign`: command-line mistakes in the house format; a campaign killed with SIGKILL at random moments, several times, then rerun to completion,
# stores exactly the runs of an uninterrupted campaign, bit for bit (compared through
# `campaign export`, whose numbers round-trip exactly); none lost, none duplicated. Also: a
# rerun of a complete store runs nothing; a changed campaign file is refused (exit 1) until
# --new; SIGTERM (as Ctrl-C's SIGINT, which a script's background job ignores) stops after the
# runs in flight with status 143, keeping every run done.
# Usage: campaign_kill.sh AUVSIM SOURCE_DIR
set -euo pipefail
auvsim=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
RANDOM=20261216  # seeded kill times

# 40 samples of Case 4 (3 arms, 120 runs), from the shipped campaign.
sed -e 's/^samples = .*/samples = 40/' -e "s|^scenario = .*|scenario = \"$src/data/scenarios/case4.toml\"|" \
  "$src/data/campaigns/case4-seeds.toml" > "$work/c.toml"

"$auvsim" campaign run "$work/c.toml" --store "$work/whole.sqlite" --threads 2 --quiet
"$auvsim" campaign export "$work/whole.sqlite" --out "$work/whole.csv"
[ "$(wc -l < "$work/whole.csv")" -eq 121 ] || { echo "uninterrupted store lacks runs"; exit 1; }

# The lanes' instruction set is speed only: the narrowest body stores the same runs to the bit;
# a body the processor cannot run, or no body at all, is refused before any run.
AUVSIM_LANE_BODY=sse2 "$auvsim" campaign run "$work/c.toml" --store "$work/sse2.sqlite" \
  --threads 2 --quiet
"$auvsim" campaign export "$work/sse2.sqlite" --out "$work/sse2.csv"
cmp -s "$work/whole.csv" "$work/sse2.csv" || { echo "the SSE2 lane body stored other runs"; exit 1; }
set +e
out=$(AUVSIM_LANE_BODY=avx1024 "$auvsim" campaign run "$work/c.toml" --store "$work/bad.sqlite" \
  --quiet 2>&1)
status=$?
set -e
[ "$status" -ne 0 ] && grep -qF "AUVSIM_LANE_BODY=avx1024: not a lane body; valid: sse2, avx2, avx512" <<<"$out" ||
  { echo "a bad AUVSIM_LANE_BODY: status $status: $out"; exit 1; }

# One sample rerun with its full trace gives the stored metrics to the bit.
out=$("$auvsim" campaign rerun "$work/whole.sqlite" 7 --arm smc --out "$work/rerun")
grep -q "metrics equal the stored run's, bit for bit" <<<"$out" || { echo "rerun: $out"; exit 1; }
[ -s "$work/rerun/trace.csv" ] && [ -s "$work/rerun/summary.json" ] || { echo "rerun wrote no trace"; exit 1; }
grep -q "seed = 8" <<<"$out" || { echo "rerun of sample 7 did not draw seed 8: $out"; exit 1; }

# Command-line mistakes: house format, did-you-mean, exit 2.
expect_bad() {
  local words=$1
  shift
  set +e
  out=$("$auvsim" "$@" 2>&1)
  status=$?
  set -e
  [ "$status" -eq 2 ] && grep -qF -- "$words" <<<"$out" || {
    echo "auvsim $*: status $status, no '$words' in: $out"
    exit 1
  }
}
expect_bad "no arm 'smx' in campaign 'case4-seeds'; did you mean 'smc'?" campaign rerun \
  "$work/whole.sqlite" 1 --arm smx
expect_bad "must be < 40" campaign rerun "$work/whole.sqlite" 40 --arm smc
# The report of a store: statistics files, and the markdown on standard output.
"$auvsim" campaign report "$work/whole.sqlite" --out "$work/report" >/dev/null
for f in report.md report.json summary.csv paired.csv runs.csv; do
  [ -s "$work/report/$f" ] || { echo "campaign report wrote no $f"; exit 1; }
done
grep -q "| heading_IAE | bc − bismc | 40 |" "$work/report/report.md" ||
  { echo "report lacks the paired heading IAE row"; exit 1; }
/usr/bin/python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
assert any(c["arm_a"] == "bc" and c["arm_b"] == "bismc" and c["metric"] == "heading_IAE"
           and c["pairs"] == 40 for c in r["comparisons"]), "no paired heading IAE row"
assert {m["name"]: m["unit"] for m in r["metrics"]}["heading_IAE"] == "deg·s"
' "$work/report/report.json" || { echo "report.json lacks what report.md shows"; exit 1; }

kills=0
for attempt in 1 2 3 4 5; do
  "$auvsim" campaign run "$work/c.toml" --store "$work/killed.sqlite" --threads 2 --quiet &
  pid=$!
  sleep "0.$((RANDOM % 9 + 1))"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
done
echo "killed $kills times"
"$auvsim" campaign run "$work/c.toml" --store "$work/killed.sqlite" --threads 1 --quiet
"$auvsim" campaign export "$work/killed.sqlite" --out "$work/killed.csv"
# The exports differ only in nothing: same rows, same bits. (wall_s is not exported.)
if ! cmp -s "$work/whole.csv" "$work/killed.csv"; then
  echo "a killed and resumed campaign differs from an uninterrupted one:"
  diff "$work/whole.csv" "$work/killed.csv" | head -5
  exit 1
fi

# A complete store: nothing to run.
out=$("$auvsim" campaign run "$work/c.toml" --store "$work/killed.sqlite" 2>&1)
grep -q "120 stored, 0 to run" <<<"$out" || { echo "rerun of a complete store: $out"; exit 1; }

# A changed campaign file against the store: refused, with the way out named.
sed -i 's/^samples = 40/samples = 41/' "$work/c.toml"
set +e
out=$("$auvsim" campaign run "$work/c.toml" --store "$work/killed.sqlite" 2>&1)
status=$?
set -e
[ "$status" -eq 1 ] && grep -q -- "--new" <<<"$out" || {
  echo "changed campaign not refused ($status): $out"
  exit 1
}

# SIGTERM: stops after the runs in flight, exit 143, every finished run kept.
sed -i 's/^samples = 41/samples = 200/' "$work/c.toml"
"$auvsim" campaign run "$work/c.toml" --store "$work/int.sqlite" --threads 2 --quiet &
pid=$!
for _ in $(seq 600); do  # until the first batch is stored (slow under the sanitizers)
  sleep 0.1
  [ -f "$work/int.sqlite" ] || continue
  n=$("$auvsim" campaign export "$work/int.sqlite" 2>/dev/null | wc -l || true)
  [ "${n:-0}" -gt 1 ] && break
done
kill -TERM "$pid"
set +e
wait "$pid"
status=$?
set -e
[ "$status" -eq 143 ] || { echo "SIGTERM gave status $status, expected 143"; exit 1; }
"$auvsim" campaign export "$work/int.sqlite" --out "$work/int.csv"
rows=$(($(wc -l < "$work/int.csv") - 1))
[ "$rows" -gt 0 ] && [ "$rows" -lt 600 ] || { echo "after SIGTERM the store holds $rows runs"; exit 1; }
expect_bad "unknown command 'rnu' of 'auvsim campaign'; did you mean 'run'?" campaign rnu x
expect_bad "give a command of 'auvsim campaign': run, export" campaign
expect_bad "did you mean '--store'?" campaign run "$work/c.toml" --stor x
expect_bad "key 'samples'" campaign run <(sed 's/^samples = .*/samples = -3/' "$work/c.toml") \
  --store "$work/bad.sqlite"
echo "cli.campaign: ok ($kills kills; $rows runs stored before SIGTERM)"
