#!/usr/bin/env bash
# Runs two builds' benchmarks in alternation on the same machine (same load, same thermal
# state) and prints each benchmark's median per build. Usage:
#   scripts/compare-bench.sh OLD_BENCH NEW_BENCH [ROUNDS]
# e.g. after `git worktree add /tmp/old <commit>` and a Release build there.
set -euo pipefail
old=$1
new=$2
rounds=${3:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for r in $(seq "$rounds"); do
  for which in old new; do
    bin=$old
    [ "$which" = new ] && bin=$new
    "$bin" --benchmark_min_time=0.5 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
      --benchmark_format=csv 2>/dev/null | grep '_median"' >> "$out/$which.csv"
  done
done
/usr/bin/python3 - "$out/old.csv" "$out/new.csv" <<'PY'
import csv, statistics, sys
def read(path):
    values = {}
    for row in csv.reader(open(path)):
        name = row[0].replace('_median', '')
        values.setdefault(name, []).append((float(row[3]), row[4]))  # cpu_time, unit
    return {k: (statistics.median(v[0] for v in vs), vs[0][1]) for k, vs in values.items()}
old, new = read(sys.argv[1]), read(sys.argv[2])
print(f"{'benchmark':32} {'before':>12} {'after':>12} {'change':>8}")
for name in sorted(set(old) | set(new), key=lambda n: list(new).index(n) if n in new else 99):
    o = f"{old[name][0]:.3g} {old[name][1]}" if name in old else "-"
    n = f"{new[name][0]:.3g} {new[name][1]}" if name in new else "-"
    c = f"{100 * (new[name][0] / old[name][0] - 1):+.0f}%" if name in old and name in new else ""
    print(f"{name:32} {o:>12} {n:>12} {c:>8}")
PY
