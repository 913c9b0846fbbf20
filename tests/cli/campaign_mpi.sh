#!/usr/bin/env bash
# A campaign (and a tuning) stores the same bits on 1 thread, 2 threads (auvsim) and 3 MPI ranks (auvsim-mpi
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
# The ranks take blocks of 8 runs in lockstep; --one-at-a-time hands out single runs.
mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/c.toml" --store "$work/mpi1.sqlite" \
  --one-at-a-time --quiet
for s in one two mpi mpi1; do "$auvsim" campaign export "$work/$s.sqlite" --out "$work/$s.csv"; done
[ "$(wc -l < "$work/one.csv")" -eq 37 ] || { echo "the 1-thread store lacks runs"; exit 1; }
cmp "$work/one.csv" "$work/two.csv" || { echo "2 threads differ from 1"; exit 1; }
cmp "$work/one.csv" "$work/mpi.csv" || { echo "3 MPI ranks differ from 1 thread"; exit 1; }
cmp "$work/one.csv" "$work/mpi1.csv" || { echo "3 MPI ranks, one run at a time, differ"; exit 1; }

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

# MPI behaves like threads. A changed campaign exits 1 as under threads, reported once.
sed 's/^samples = 12/samples = 13/' "$work/c.toml" > "$work/changed.toml"
"$auvsim" campaign run "$work/c.toml" --store "$work/threads.sqlite" --threads 1 --quiet
set +e
threads_out=$("$auvsim" campaign run "$work/changed.toml" --store "$work/threads.sqlite" --quiet 2>&1)
threads_status=$?
out=$(mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/changed.toml" --store "$work/mpi.sqlite" --quiet 2>&1)
status=$?
set -e
[ "$status" -eq "$threads_status" ] && [ "$status" -eq 1 ] ||
  { echo "a changed campaign exits $status under MPI, $threads_status under threads: $out"; exit 1; }
[ "$(grep -c "holds another campaign" <<<"$out")" -eq 1 ] || { echo "not reported once: $out"; exit 1; }
# A bad campaign file: exit 2, reported once (every rank reads it; rank 0 speaks).
echo 'samples = 0' >"$work/bad.toml"
cat "$work/c.toml" >>"$work/bad.toml"
set +e
out=$(mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/bad.toml" --store "$work/bad.sqlite" --quiet 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || { echo "a bad campaign under MPI exits $status: $out"; exit 1; }
[ "$(grep -c "^error:" <<<"$out")" -eq 1 ] || { echo "a bad campaign reported per rank: $out"; exit 1; }
# SIGTERM to mpirun: rank 0 stops handing out runs, stores those in flight and says so; the
# store resumes to the same bits. (mpirun itself exits 1 whenever it is signalled.)
sed -e 's/^samples = .*/samples = 400/' -e "s|^scenario = .*|scenario = \"$src/data/scenarios/case4.toml\"|" \
  "$src/data/campaigns/case4-seeds.toml" > "$work/long.toml"
mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/long.toml" --store "$work/long.sqlite" \
  --quiet 2>"$work/term.err" &
pid=$!
for _ in $(seq 100); do  # until rank 0 has made the store and the runs are under way
  [ -s "$work/long.sqlite" ] && break
  sleep 0.1
done
sleep 0.5
kill -TERM "$pid"
wait "$pid" || true
grep -q "interrupted by SIGTERM: .* runs stored in this call" "$work/term.err" ||
  { echo "SIGTERM under MPI: $(cat "$work/term.err")"; exit 1; }
# kill -9 of mpirun: within seconds no rank is left (none goes on writing the store).
mpirun --oversubscribe -n 3 "$auvsim_mpi" campaign run "$work/long.toml" --store "$work/long.sqlite" \
  --quiet 2>/dev/null &
pid=$!
sleep 1
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
for _ in $(seq 50); do
  pgrep -f "campaign run $work/long.toml" >/dev/null || break
  sleep 0.1
done
! pgrep -f "campaign run $work/long.toml" >/dev/null || { echo "ranks outlived mpirun -9"; exit 1; }

# A tuning under mpirun: every evaluation's runs spread over the ranks, the same evaluations bit
# for bit as on threads (every column of evaluations.csv but the wall time, the sixth).
sed -e 's/^samples = 24/samples = 6/; s/^samples = 100/samples = 6/' \
  -e 's/^evaluations = .*/evaluations = 10/; s/^polish_evaluations = .*/polish_evaluations = 4/' \
  -e "s|^scenario = .*|scenario = \"$src/data/scenarios/case4.toml\"|" \
  "$src/data/tuning/sprite200-case4-heading-smc.toml" >"$work/t.toml"
"$auvsim" tune "$work/t.toml" --store "$work/t-threads.sqlite" --quiet >/dev/null
out=$(mpirun --oversubscribe -n 3 "$auvsim_mpi" tune "$work/t.toml" --store "$work/t-mpi.sqlite" 2>&1)
grep -q "3 MPI ranks (2 computing)" <<<"$out" || { echo "tuning not spread over ranks: $out"; exit 1; }
for s in threads mpi; do "$auvsim" tune report "$work/t-$s.sqlite" --out "$work/t-$s" >/dev/null; done
cmp <(cut -d, -f1-5,7- "$work/t-threads/evaluations.csv") <(cut -d, -f1-5,7- "$work/t-mpi/evaluations.csv") ||
  { echo "a tuning under 3 MPI ranks differs from threads"; exit 1; }
echo "cli.campaign_mpi: ok (1 thread = 2 threads = 3 ranks, bit for bit; a tuning too)"
