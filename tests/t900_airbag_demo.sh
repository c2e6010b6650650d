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
# iterations, 52 s wall; the top centre settles at 76.9 mm, asymmetry at most 2e-10.
# T900_N / T900_STEPS override the mesh and step count, only to check the test itself.
PARASOL=${PARASOL:-build/parasol}
# The full run takes ~1 minute of both cores (third session: 6 min, so it was opt-in); it is
# part of `make test` and CI now. PARASOL_SKIP_LONG_TESTS=1 skips it.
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
# exactly what `make demo` runs: 2 ranks x 1 thread, block Jacobi, Eisenstat-Walker forcing
OMP_NUM_THREADS=1 mpirun --oversubscribe -np 2 "$PARASOL" run "$dir/airbag.inp" --out "$dir/out" \
  --precond bjacobi --forcing ew > "$dir/log" 2>&1
rc=$?
[ $rc -eq 0 ] || { err "run exited $rc"; tail -5 "$dir/log"; exit 1; }
inc=$(sed -n 's/^verification: \([0-9]*\) increments.*/\1/p' "$dir/log")
[ -n "$inc" ] && [ "$inc" -ge "$STEPS" ] || err "verification line: $(grep '^verification' "$dir/log")"
h="$dir/out/history-CENTER.csv"
[ -s "$h" ] || { err "no history-CENTER.csv"; exit 1; }
awk -F, -v tend="$(awk -v s="$STEPS" 'BEGIN { print s * 1e-4 }')" -v L=0.3048 '
  function abs(x) { return x < 0 ? -x : x }
  NR == 1 { if ($0 != "time,node,u1,u2,u3") { print "bad header " $0; bad = 1 }; next }
  { for (k = 1; k <= 5; k++) if ($k !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) { print "row " NR ": non-finite or malformed " $k; bad = 1; exit }
    if ($1 != t) { if (cnt % 2) { print "time " t ": " cnt " rows"; bad = 1 }; t = $1; cnt = 0 }
    cnt++
    if (cnt == 1) { id1 = $2; z1 = $5; next }
    top = ($2 + 0 > id1 + 0) ? $5 : z1; bot = ($2 + 0 > id1 + 0) ? z1 : $5
    if (!(top > 0 && bot < 0)) { printf "t=%s: top u3 %.6g, bottom u3 %.6g (want top > 0 > bottom)\n", t, top, bot; bad = 1; exit }
    if (abs(top + bot) > 1e-6 * abs(top)) { printf "t=%s: asymmetric inflation, u3 top %.17g, bottom %.17g\n", t, top, bot; bad = 1; exit }
    n++; tt[n] = t + 0; zz[n] = top; lt = t }
  END { if (bad) exit 1
        if (abs(lt - tend) > 1e-9) { print "last time " lt ", want " tend; exit 1 }
        zf = zz[n]
        if (zf < 0.2 * L || zf > 0.3 * L) { printf "final top u3 %.6g m: not a pillow (0.2..0.3 L)\n", zf; exit 1 }
        for (i = 1; i <= n; i++)
          if (tt[i] >= 0.01 - 1e-9 && abs(zz[i] - zf) > 0.01 * zf) {
            printf "t=%.6g: top u3 %.6g m, final %.6g m: the pillow does not hold\n", tt[i], zz[i], zf; exit 1 } }' \
  "$h" > "$dir/check" || err "$(cat "$dir/check")"
exit $fail
