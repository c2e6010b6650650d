#!/bin/sh
# run.sh: Jacobi-GMRES vs BoomerAMG-GMRES on the airbag proxy, 1 and 2 ranks (README.md).
#   experiments/solver/run.sh [n]      n: elements per side (default 50)
# Writes results/bench_np1.txt, results/bench_np2.txt and results/bench.csv.
set -e
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
make -s "$BUILD/experiments/solver/bench"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
out=experiments/solver/results
mkdir -p "$out"
n=${1:-50}
echo "np,preconditioner,its_1e-3,its_1e-6,its_1e-8,s_1e-3,s_1e-6,s_1e-8,setup_s,vcycle_s" > "$out/bench.csv"
for np in 1 2; do
  mpirun --oversubscribe -np $np "$BUILD/experiments/solver/bench" --n "$n" --reps 3 > "$out/bench_np$np.txt"
  grep -v '^csv,' "$out/bench_np$np.txt"
  grep '^csv,' "$out/bench_np$np.txt" | sed 's/^csv,//' >> "$out/bench.csv"
done
