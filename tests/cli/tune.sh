#!/usr/bin/env bash
# `auvsim tune` as a user meets it (docs/tuning-format.md): a shipped-style tuning run from
# another folder with relative paths; killed with SIGKILL at random moments, several times, then
# resumed to the same evaluations bit for bit as an uninterrupted tuning (every column of
# evaluations.csv but the wall time); the report's files; a changed tuning file refused naming
# its line; command-line mistakes.
# Usage: tune.sh AUVSIM SOURCE_DIR
set -euo pipefail
auvsim=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
# shellcheck source=expect.sh
source "$(dirname "${BASH_SOURCE[0]}")/expect.sh"

# A project as a user has it: tuning/, scenarios/, vehicles/; a shipped tuning made small.
mkdir -p "$work/project/tuning"
cp -r "$src/data/scenarios" "$src/data/vehicles" "$work/project/"
sed -e 's/^samples = 24/samples = 8/; s/^samples = 100/samples = 8/' \
  -e 's/^evaluations = .*/evaluations = 16/; s/^polish_evaluations = .*/polish_evaluations = 8/' \
  "$src/data/tuning/sprite200-case4-heading-smc.toml" >"$work/project/tuning/t.toml"
cd "$work/project"

"$auvsim" validate tuning/t.toml | grep -q "valid tuning" || fail "validate does not know a tuning"
"$auvsim" tune tuning/t.toml --store results/whole.sqlite --threads 2 >"$work/best.toml" 2>"$work/progress.txt"
grep -q "^\[heading.gains.smc\]" "$work/best.toml" || fail "no best gains on standard output"
grep -q "evaluation 1 of at most 27" "$work/progress.txt" || fail "no progress: $(cat "$work/progress.txt")"
(cd tuning && "$auvsim" tune report ../results/whole.sqlite --out ../results/whole-report >/dev/null)
for f in report.md evaluations.csv best-gains.toml test-comparison.md; do
  [ -s "results/whole-report/$f" ] || fail "tune report wrote no $f"
done
grep -q "| heading_IAE | 8 |" results/whole-report/report.md || fail "no paired test row"

kills=0
for attempt in 1 2 3 4 5 6; do
  "$auvsim" tune tuning/t.toml --store results/killed.sqlite --threads 2 --quiet >/dev/null &
  pid=$!
  sleep "0.$((RANDOM % 6))$((RANDOM % 10))"
  if kill -9 "$pid" 2>/dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2>/dev/null || true
done
echo "killed $kills times"
(cd / && "$auvsim" tune "$work/project/tuning/t.toml" --store "$work/project/results/killed.sqlite" \
  --threads 1 --quiet >"$work/best-resumed.toml")
cmp -s <(grep -v "^#" "$work/best.toml") <(grep -v "^#" "$work/best-resumed.toml") ||
  fail "resumed best gains differ"
"$auvsim" tune report results/killed.sqlite --out results/killed-report >/dev/null
# Every column but wall_s (the sixth).
if ! cmp -s <(cut -d, -f1-5,7- results/whole-report/evaluations.csv) \
  <(cut -d, -f1-5,7- results/killed-report/evaluations.csv); then
  diff <(cut -d, -f1-5,7- results/whole-report/evaluations.csv) \
    <(cut -d, -f1-5,7- results/killed-report/evaluations.csv) | head -5
  fail "a killed and resumed tuning differs from an uninterrupted one"
fi

# A changed tuning file: refused, naming the line, with the way out.
sed -i 's/^seed = 1$/seed = 3/' tuning/t.toml
expect 1 "was 'seed = 1', is now 'seed = 3'" "$auvsim" tune tuning/t.toml --store results/whole.sqlite
expect 1 "--new" "$auvsim" tune tuning/t.toml --store results/whole.sqlite

# Command-line mistakes.
expect 2 "--store" "$auvsim" tune tuning/t.toml
expect 2 "tuning_file" "$auvsim" tune --store x.sqlite
expect 2 "file not found" "$auvsim" tune tuning/none.toml --store x.sqlite
expect 1 "not an auvsim tuning store" "$auvsim" tune report tuning/t.toml
expect 2 "unknown option" "$auvsim" tune tuning/t.toml --store x.sqlite --thread 2
echo "tune: ok"
