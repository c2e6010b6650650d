# t431_precond_fallback: with the preconditioner not chosen, block Jacobi gives way to AMG
# when it leaves GMRES at its cap, and a chosen one is kept.
#  - gen hencky --n 32 (3072 M3D4, a prestressed flat disc): block Jacobi stalls at the
#    2000-iteration cap in the second increment (it ended in exit 2 after 10 cut-backs and
#    ~70 s before); by default the run notes the fallback once and ends with the centre
#    deflection within 0.5 % of Hencky's w0 = 0.65344 a (p a / (E t))^(1/3);
#  - PRECONDITIONER=BJACOBI in the deck: no fallback note, GMRES stays on block Jacobi (more
#    than one capped solve in the Newton trace; the run is stopped after 10 s);
#  - kill after 4 increments with a checkpoint every 2, restart from increment 2 (after the
#    fallback): the history is the uninterrupted run's, byte for byte (the run goes back to
#    block Jacobi at each checkpoint, as a restart from it does).
. tests/lib/common.sh
"$PARASOL" gen hencky --n 32 > "$T/h.inp" || fail "gen hencky"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --out "$T/d" --threads 1 2> "$T/d.err" > /dev/null || fail "default run: $(tail -1 "$T/d.err")"
n=$(grep -c "note: at t=.* block Jacobi left GMRES at its cap of 2000 iterations: AMG for the rest of the step" "$T/d.err")
[ "$n" = 1 ] || fail "$n fallback notes: $(cat "$T/d.err")"
w=$(awk -F, 'NR > 1 && $1 == 1 { print -$5 }' "$T/d/history-CENTER.csv")
close "$w" "$(awk 'BEGIN { printf "%.17g", 0.65344 * 0.1 * (10 * 0.1 / (1e8 * 1e-4)) ^ (1 / 3) }')" 0.005 ||
  fail "centre deflection $w against Hencky's"
sed 's/^\*STEP/*SOLVER, PRECONDITIONER=BJACOBI\n*STEP/' "$T/h.inp" > "$T/hb.inp"
grep -q '^\*SOLVER, PRECONDITIONER=BJACOBI$' "$T/hb.inp" || fail "no *SOLVER line written"
PARASOL_TRACE_NEWTON=1 OMP_NUM_THREADS=1 timeout 10 "$PARASOL" run "$T/hb.inp" --out "$T/b" --threads 1 2> "$T/b.err" > /dev/null
grep -q "note:" "$T/b.err" && fail "PRECONDITIONER=BJACOBI fell back: $(grep note: "$T/b.err")"
n=$(grep -c "gmres: .* 2000 iterations  not converged: iteration limit" "$T/b.err")
[ "$n" -ge 2 ] || fail "PRECONDITIONER=BJACOBI: $n capped solves in 10 s (want block Jacobi kept after its first)"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --out "$T/u" --threads 1 --quiet --checkpoint-every 2 || fail "uninterrupted run"
PARASOL_TEST_HOOKS=kill-after=4 OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --out "$T/k" --threads 1 --quiet --checkpoint-every 2
[ -f "$T/k/checkpoint-00000002.bin" ] || fail "no checkpoint at increment 2"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --out "$T/k" --threads 1 --quiet --checkpoint-every 2 \
  --restart "$T/k/checkpoint-00000002.bin" || fail "restart"
cmp "$T/u/history-CENTER.csv" "$T/k/history-CENTER.csv" || fail "restarted history differs"
exit 0
