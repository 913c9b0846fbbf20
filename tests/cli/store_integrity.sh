#!/usr/bin/env bash
# A campaign store as users meet it (docs/campaigns.md, "The store"):
#  1. its identity is the content of the campaign, base scenario and vehicle, not how their
#     paths were typed: the same campaign resumes from another folder, with ./ and with an
#     absolute path, and `campaign rerun` works on a store made from relative paths;
#  2. one writer at a time: a second `campaign run` (or one with --new) on a store being
#     written is refused, naming the writing process, and the store is left as it was;
#  3. no output overwrites a store or an input: `export --out` naming the store, another
#     store or the campaign file is refused;
#  4. a damaged store is refused by run, report and export, never read in part;
#  5. `--store ''` is refused, and a missing parent folder of --store is created;
#  6. report and export read a store in a folder the user cannot write;
#  7. an arm whose every run failed shows n 0 and "—", never statistics.
# Usage: store_integrity.sh AUVSIM SOURCE_DIR
set -euo pipefail
auvsim=$(realpath "$1")
src=$(realpath "$2")
work=$(mktemp -d)
trap 'chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT

# shellcheck source=expect.sh
source "$(dirname "${BASH_SOURCE[0]}")/expect.sh"

# A project folder as a user has it: campaigns/, scenarios/, vehicles/, paths relative.
mkdir -p "$work/project/campaigns"
cp -r "$src/data/scenarios" "$src/data/vehicles" "$work/project/"
sed -e 's/^samples = .*/samples = 6/' "$src/data/campaigns/case4-seeds.toml" \
  >"$work/project/campaigns/c.toml"
cd "$work/project"

# 5. An empty --store is refused; a missing parent folder is created.
expect 2 "--store" "$auvsim" campaign run campaigns/c.toml --store '' --quiet
"$auvsim" campaign run campaigns/c.toml --store results/deep/s.sqlite --threads 2 --quiet
[ -s results/deep/s.sqlite ] || fail "the store's parent folders were not created"
"$auvsim" campaign export results/deep/s.sqlite --out whole.csv
[ "$(wc -l <whole.csv)" -eq 19 ] || fail "the store lacks runs"

# 1. The same campaign, typed three other ways and from two other folders: nothing to run.
for how in "./campaigns/c.toml --store ./results/deep/s.sqlite" \
  "$work/project/campaigns/c.toml --store $work/project/results/deep/s.sqlite"; do
  # shellcheck disable=SC2086
  expect 0 "18 stored, 0 to run" "$auvsim" campaign run $how --threads 1
done
(cd campaigns && expect 0 "18 stored, 0 to run" "$auvsim" campaign run c.toml \
  --store ../results/deep/s.sqlite --threads 1)
(cd / && expect 0 "18 stored, 0 to run" "$auvsim" campaign run "$work/project/campaigns/c.toml" \
  --store "$work/project/results/deep/s.sqlite" --threads 1)
# A content change is still a change, wherever it is typed from.
sed -i 's/^samples = 6/samples = 7/' campaigns/c.toml
expect 1 "holds another campaign" "$auvsim" campaign run campaigns/c.toml \
  --store results/deep/s.sqlite --quiet
sed -i 's/^samples = 7/samples = 6/' campaigns/c.toml
# rerun of a store made from relative paths, from the project and from another folder.
expect 0 "bit for bit" "$auvsim" campaign rerun results/deep/s.sqlite 3 --arm smc --out rerun1
(cd / && expect 0 "bit for bit" "$auvsim" campaign rerun "$work/project/results/deep/s.sqlite" 3 \
  --arm bc --out "$work/rerun2")

# 3. Outputs that would overwrite the store, another store or an input are refused.
cp results/deep/s.sqlite other.sqlite
before=$(sha256sum results/deep/s.sqlite | cut -d' ' -f1)
expect 2 "is the store being read" "$auvsim" campaign export results/deep/s.sqlite \
  --out ./results/deep/s.sqlite
expect 2 "is an SQLite database" "$auvsim" campaign export results/deep/s.sqlite \
  --out other.sqlite
expect 2 "is the campaign file of the store" "$auvsim" campaign export results/deep/s.sqlite \
  --out campaigns/c.toml
[ "$(sha256sum results/deep/s.sqlite | cut -d' ' -f1)" = "$before" ] || fail "export changed the store"
grep -q '^name = ' campaigns/c.toml || fail "export overwrote the campaign file"

# 2. One writer at a time. A long campaign is written in the background; a second writer and
# a --new are refused while it runs, naming its process, and leave its store alone.
sed -e 's/^samples = .*/samples = 400/' "$src/data/campaigns/case4-seeds.toml" \
  >campaigns/long.toml
"$auvsim" campaign run campaigns/long.toml --store long.sqlite --threads 1 --quiet &
writer=$!
for _ in $(seq 100); do
  [ -s long.sqlite ] && break
  sleep 0.1
done
sleep 0.5
kill -0 "$writer" 2>/dev/null || fail "the long campaign ended before the second writer started"
expect 1 "process $writer" "$auvsim" campaign run campaigns/long.toml --store long.sqlite --quiet
expect 1 "is being written by" "$auvsim" campaign run campaigns/c.toml --store long.sqlite \
  --new --quiet
# Reading while it is written works.
"$auvsim" campaign export long.sqlite --out partial.csv
kill -TERM "$writer"
set +e
wait "$writer"
status=$?
set -e
[ "$status" -eq 143 ] || fail "the writer exited $status after SIGTERM (expected 143)"
grep -q "case4-seeds" <("$auvsim" campaign report long.sqlite) || fail "the store was relabelled"

# A writer killed with SIGKILL holds no lock: the next run resumes.
"$auvsim" campaign run campaigns/long.toml --store long.sqlite --threads 1 --quiet &
writer=$!
sleep 1
kill -9 "$writer"
wait "$writer" 2>/dev/null || true
sed -i 's/^samples = 400/samples = 30/' campaigns/long.toml
expect 1 "holds another campaign" "$auvsim" campaign run campaigns/long.toml --store long.sqlite \
  --quiet
expect 0 "to run" "$auvsim" campaign run campaigns/long.toml --store long.sqlite --new --threads 2

# 4. A store with a garbage page in the middle of its runs is refused by every command.
cp results/deep/s.sqlite damaged.sqlite
pages=$(($(stat -c %s damaged.sqlite) / 4096))
[ "$pages" -ge 3 ] || fail "the store has $pages pages, too few to damage one in the middle"
dd if=/dev/urandom of=damaged.sqlite bs=4096 seek=$((pages - 1)) count=1 conv=notrunc \
  status=none
expect 1 "damaged" "$auvsim" campaign report damaged.sqlite
expect 1 "damaged" "$auvsim" campaign export damaged.sqlite --out damaged.csv
[ ! -e damaged.csv ] || fail "export of a damaged store wrote a file"
expect 1 "damaged" "$auvsim" campaign run campaigns/c.toml --store damaged.sqlite --quiet

# 7. Arms whose every run failed (a start at 89.5° of pitch, past the 5-DOF model's 85°) show
# n 0 and "—", never statistics.
cat >campaigns/failing.toml <<'EOF2'
name = "failing"
scenario = "../scenarios/case1.toml"
samples = 3
seed = 1
[[arms]]
name = "bc"
controller = "bc"
[[arms]]
name = "smc"
controller = "smc"
[[vary]]
parameter = "initial.theta_deg"
distribution = "uniform"
min = 89.5
max = 89.9
EOF2
"$auvsim" campaign run campaigns/failing.toml --store failing.sqlite --quiet
"$auvsim" campaign report failing.sqlite --out failing >/dev/null
grep -qF "| heading_IAE | bc | 0 | — [—, —] | — | — | — | — | — |" failing/report.md ||
  fail "an arm with no finished run shows statistics: $(grep heading_IAE failing/report.md)"
grep -qF "| heading_IAE | bc − smc | 0 | — [—, —] | — | — | — |" failing/report.md ||
  fail "a comparison without pairs shows statistics: $(grep 'bc − smc' failing/report.md)"
grep -q "^bc,heading_IAE,0,,,,,,,,$" failing/summary.csv ||
  fail "summary.csv gives numbers for an arm with no finished run"

# 6. A store in a folder the user cannot write: report and export work, run says why not.
mkdir shared
cp results/deep/s.sqlite shared/s.sqlite
chmod a-w shared shared/s.sqlite
as_reader=()
reader_bin=$auvsim
if [ "$(id -u)" -eq 0 ]; then
  # root writes everywhere: read as an unprivileged user, as a colleague would, with a copy of
  # the command that user can run wherever the build tree is (/root is not theirs to enter).
  command -v setpriv >/dev/null || { echo "SKIP: read-only store (no setpriv)"; exit 0; }
  chmod a+rx "$work" "$work/project"
  install -m 755 "$auvsim" "$work/auvsim-reader"
  reader_bin=$work/auvsim-reader
  as_reader=(setpriv --reuid=65534 --regid=65534 --clear-groups)
fi
"${as_reader[@]}" "$reader_bin" campaign report shared/s.sqlite >report.md ||
  fail "report of a read-only store failed"
grep -q "case4-seeds" report.md || fail "report of a read-only store is empty"
"${as_reader[@]}" "$reader_bin" campaign export shared/s.sqlite >shared.csv ||
  fail "export of a read-only store failed"
cmp -s shared.csv whole.csv || fail "export of a read-only store differs"
expect 1 "write" "${as_reader[@]}" "$reader_bin" campaign run campaigns/c.toml \
  --store shared/s.sqlite --quiet

echo "store integrity: ok"
