#!/bin/sh
# t607_airbag_pillow: the airbag scene's defaults hold the inflated pillow (docs/SCENES.md).
# A 24x24-per-sheet bag (`gen airbag --n 24 --steps 300`, every other key the scene's default:
# HHT alpha -1/3, damping 2000/s, 1e-4 s) on 2 ranks with block Jacobi + Eisenstat-Walker:
#   - the top centre rises (u3 > 0), the bottom one sinks, mirror images to 1e-6 relative at every
#     printed time (the deck is symmetric about z = 0);
#   - from 10 ms to the end (30 ms) the top centre's u3 stays within 1 % of its final value, and
#     the final value is a pillow: 0.2 to 0.3 of the side (an inextensible square pillow inflates
#     to ~0.25 L; the 12x12 bag settles at 0.251 L);
#   - Newton needs at most 8 iterations per increment on average (a collapsing bag needs ~15).
# It can fail: with --alpha -0.1 the same bag collapses at ~21 ms (the centres come back to the
# mid-plane and the sheets pass through each other; experiments/stability/run.sh §5).
. "$(dirname "$0")/lib/common.sh"
export OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
"$PARASOL" gen airbag --n 24 --steps 300 --print 10 ${T607_KEYS:-} > "$T/bag.inp" || fail "gen airbag"
mpirun --oversubscribe -np 2 "$PARASOL" run "$T/bag.inp" --out "$T/out" --precond bjacobi --forcing ew \
  > "$T/log" 2>&1 || { tail -5 "$T/log"; fail "run exited non-zero"; }
h="$T/out/history-CENTER.csv"
[ -s "$h" ] || fail "no history-CENTER.csv"
awk -F, -v L=0.3048 -v nmin=30 -f "$(dirname "$0")/lib/pillow.awk" "$h" > "$T/check" || fail "$(cat "$T/check")"
inc=$(sed -n 's/^verification: \([0-9]*\) increments, \([0-9]*\) Newton.*/\1/p' "$T/log")
nwt=$(sed -n 's/^verification: \([0-9]*\) increments, \([0-9]*\) Newton.*/\2/p' "$T/log")
[ -n "$inc" ] && [ -n "$nwt" ] || fail "no verification line"
[ "$nwt" -le $((8 * inc)) ] || fail "$nwt Newton iterations for $inc increments (more than 8 each)"
echo "ok: $inc increments, $nwt Newton iterations, pillow holds"
