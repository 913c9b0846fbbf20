#!/usr/bin/env bash
# A campaign stores the same bits on 1 thread, 2 threads (auvsim) and 3 MPI ranks (auvsim-mpi
# under mpirun from Debian's OpenMPI; as root it needs its allow-run-as-root variables, and
# --oversubscribe puts 3 ranks on 2 cores); auvsim without MPI refuses to run under mpirun.
# Skipped (77) where mpirun is missing. Usage: campaign_mpi.sh AUVSIM SOURCE_DIR AUVSIM_MPI
set -euo pipefail
auvsim=$1
src=$2
auvsim_mpi=$3
command -v mpirun >/dev/null || { echo "mpirun not found: skipped"; exit 77; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# OpenMPI's own allocations are reported as leaks by LeakSanitizer in the sanitizer build.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed -e 's/^samples = .*/samples = 12/' -e "s|^scenario = .*|scenario = \"$src/data/scenarios/case2.toml\"|" \
  "$src/data/campaigns/model-error.toml" > "$work/c.toml"

"$auvsim" campaign run "$work/c.toml" --store "$work/one.sqlite" --threads 1 --quiet
"$auvsim" campaign run "$work/c.toml" --store "$work/two.sqlite" --threads 2 --quiet
# The auvsim without MPI refuses to run under mpirun (each rank would run the whole campaign).
set +e
out=$(mpirun --oversubscribe -n 2 "$auvsim" campaign run "$work/c.toml" --store "$work/no.sqlite" 2>&1)
status=$?
set -e
[ "$status" -ne 0 ] && grep -q "run auvsim-mpi" <<<"$out" || {
  echo "auvsim without MPI under mpirun ($status): $out"
  exit 1
}
set +e
out=$(mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/c.toml" --store "$work/mpi.sqlite" 2>&1)
status=$?
set -e
[ "$status" -eq 0 ] || { echo "mpirun -n 3 failed ($status): $out"; exit 1; }
grep -q "on 3 MPI ranks (2 computing)" <<<"$out" || { echo "not spread over ranks: $out"; exit 1; }
for s in one two mpi; do "$auvsim" campaign export "$work/$s.sqlite" --out "$work/$s.csv"; done
[ "$(wc -l < "$work/one.csv")" -eq 37 ] || { echo "the 1-thread store lacks runs"; exit 1; }
cmp "$work/one.csv" "$work/two.csv" || { echo "2 threads differ from 1"; exit 1; }
cmp "$work/one.csv" "$work/mpi.csv" || { echo "3 MPI ranks differ from 1 thread"; exit 1; }

# Resuming under MPI: a partial store (a first mpirun killed) completes to the same bits.
mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/c.toml" --store "$work/part.sqlite" --quiet &
pid=$!
sleep 1
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
pkill -9 -f "campaign run $work/c.toml --store $work/part.sqlite" 2>/dev/null || true
mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/c.toml" --store "$work/part.sqlite" --quiet
"$auvsim" campaign export "$work/part.sqlite" --out "$work/part.csv"
cmp "$work/one.csv" "$work/part.csv" || { echo "a killed and resumed MPI campaign differs"; exit 1; }
echo "cli.campaign_mpi: ok (1 thread = 2 threads = 3 ranks, bit for bit)"
