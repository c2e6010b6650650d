#!/bin/sh
# t900_airbag_demo: the study's airbag (`parasol gen airbag`: 2 x 50 x 50 M3D4, 5000 elements,
# 5002 nodes, 500 steps of 1e-4 s) runs its 500 steps (issue 3, "The airbag demo runs its 500
# steps"):
#   - exit code 0, the verification line reports at least 500 increments (cut-backs add more);
#   - history-CENTER.csv has only finite values and its last row is at t = 0.05 s;
#   - the bag inflates outward and symmetrically: at every printed time the top sheet's centre
#     (the larger node id) has u3 > 0, the bottom's u3 < 0, mirror images to 1e-6 relative;
#   - the pillow holds (it collapsed with the old alpha -0.1, docs/SCENES.md): from 10 ms to the
#     end the top centre's u3 stays within 1 % of its final value, which is 0.2 to 0.3 of the side.
# Measured (4035e4f + alpha -1/3, 2 ranks, bjacobi, EW): 505 increments, 1868 Newton
# iterations, 52 s wall; the top centre settles at 76.9 mm, asymmetry at most 2e-10 (make demo
# of eac7b7f, with the correction floor: 1799 Newton iterations, 48 s, asymmetry 8.6e-9).
# T900_N / T900_STEPS override the mesh and step count, only to check the test itself.
PARASOL=${PARASOL:-build/parasol}
# The full run takes ~1 minute of both cores; it is part of `make test` and CI.
# PARASOL_SKIP_LONG_TESTS=1 skips it.
if [ -n "${PARASOL_SKIP_LONG_TESTS:-}" ] && [ -z "${T900_N:-}${T900_STEPS:-}" ]; then
  echo "skipped: PARASOL_SKIP_LONG_TESTS is set (the 500-step airbag takes ~1 min of both cores)"
  exit 77
fi
N=${T900_N:-50}
STEPS=${T900_STEPS:-500}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE
fail=0
err() { echo "t900_airbag_demo: $*"; fail=1; }

"$PARASOL" gen airbag --n "$N" --steps "$STEPS" > "$dir/airbag.inp" || { echo "gen airbag failed"; exit 1; }
# exactly what `make demo` runs: 2 ranks x 1 thread, no solver options (the defaults)
OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 "$PARASOL" run "$dir/airbag.inp" --out "$dir/out" > "$dir/log" 2>&1
rc=$?
[ $rc -eq 0 ] || { err "run exited $rc"; tail -5 "$dir/log"; exit 1; }
inc=$(sed -n 's/^verification: \([0-9]*\) increments.*/\1/p' "$dir/log")
[ -n "$inc" ] && [ "$inc" -ge "$STEPS" ] || err "verification line: $(grep '^verification' "$dir/log")"
h="$dir/out/history-CENTER.csv"
[ -s "$h" ] || { err "no history-CENTER.csv"; exit 1; }
awk -F, -v L=0.3048 -v tend="$(awk -v s="$STEPS" 'BEGIN { print s * 1e-4 }')" \
  -f "$(dirname "$0")/lib/pillow.awk" "$h" > "$dir/check" || err "$(cat "$dir/check")"
exit $fail
