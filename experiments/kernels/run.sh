#!/bin/sh
# run.sh: kernel micro-benchmark; writes results/kernels.csv and prints the table.
#   KTIME=seconds of CPU per repetition (default 0.1). Run from the repository root or here.
set -e
cd "$(dirname "$0")/../.."
BUILD=${BUILD:-build}
make -s "$BUILD/experiments/kernels/bench"
mkdir -p experiments/kernels/results
"$BUILD/experiments/kernels/bench" --time "${KTIME:-0.1}" --csv > experiments/kernels/results/kernels.csv
"$BUILD/experiments/kernels/bench" --time "${KTIME:-0.1}"
