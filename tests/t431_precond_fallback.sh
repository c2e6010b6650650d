# t431_precond_fallback: with the preconditioner not chosen, block Jacobi gives way to AMG
# when it leaves the Krylov method at its cap, and a chosen one is kept.
#  - gen hencky --n 32 (3072 M3D4, a prestressed flat disc): with the default CG block Jacobi
#    converges (at most ~160 iterations a solve): no fallback, the centre deflection within
#    0.5 % of Hencky's w0 = 0.65344 a (p a / (E t))^(1/3);
#  - with --krylov gmres, GMRES(30) on block Jacobi stalls at the 2000-iteration cap in the
#    second increment (kept there, as PRECONDITIONER=BJACOBI keeps it, the run ends in exit 2
#    after 10 cut-backs, ~70 s measured): the run notes the fallback once and ends within
#    0.5 % of w0;
#  - CG at a deck's cap (MAX GMRES=60) falls back the same way (the note names CG), and the
#    run ends within 0.5 % of w0 on AMG and GMRES;
#  - PRECONDITIONER=BJACOBI in the deck, --krylov gmres: no fallback note, GMRES stays on
#    block Jacobi (more than one capped solve in the Newton trace; stopped after 10 s);
#  - --krylov gmres, kill after 4 increments with a checkpoint every 2, restart from
#    increment 2 (after the fallback): the history is the uninterrupted run's, byte for byte
#    (the run goes back to block Jacobi at each checkpoint, as a restart from it does).
. tests/lib/common.sh
"$PARASOL" gen hencky --n 32 > "$T/h.inp" || fail "gen hencky"
w0=$(awk 'BEGIN { printf "%.17g", 0.65344 * 0.1 * (10 * 0.1 / (1e8 * 1e-4)) ^ (1 / 3) }')
centre() { awk -F, 'NR > 1 && $1 == 1 { print -$5 }' "$1/history-CENTER.csv"; }
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --out "$T/c" --threads 1 2> "$T/c.err" > /dev/null || fail "default run: $(tail -1 "$T/c.err")"
grep -q "note:" "$T/c.err" && fail "the default CG fell back: $(grep note: "$T/c.err")"
close "$(centre "$T/c")" "$w0" 0.005 || fail "default: centre deflection $(centre "$T/c") against Hencky's $w0"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --krylov gmres --out "$T/d" --threads 1 2> "$T/d.err" > /dev/null ||
  fail "--krylov gmres run: $(tail -1 "$T/d.err")"
n=$(grep -c "note: at t=.* block Jacobi left GMRES at its cap of 2000 iterations: AMG for the rest of the step" "$T/d.err")
[ "$n" = 1 ] || fail "--krylov gmres: $n fallback notes: $(cat "$T/d.err")"
close "$(centre "$T/d")" "$w0" 0.005 || fail "--krylov gmres: centre deflection $(centre "$T/d") against Hencky's $w0"
sed 's/^\*STEP/*SOLVER, MAX GMRES=60\n*STEP/' "$T/h.inp" > "$T/hc.inp"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/hc.inp" --out "$T/e" --threads 1 2> "$T/e.err" > /dev/null || fail "MAX GMRES=60 run: $(tail -1 "$T/e.err")"
n=$(grep -c "note: at t=.* block Jacobi left CG at its cap of 60 iterations: AMG for the rest of the step" "$T/e.err")
[ "$n" = 1 ] || fail "MAX GMRES=60: $n CG fallback notes: $(cat "$T/e.err")"
close "$(centre "$T/e")" "$w0" 0.005 || fail "MAX GMRES=60: centre deflection $(centre "$T/e") against Hencky's $w0"
sed 's/^\*STEP/*SOLVER, PRECONDITIONER=BJACOBI\n*STEP/' "$T/h.inp" > "$T/hb.inp"
grep -q '^\*SOLVER, PRECONDITIONER=BJACOBI$' "$T/hb.inp" || fail "no *SOLVER line written"
PARASOL_TRACE_NEWTON=1 OMP_NUM_THREADS=1 timeout 10 "$PARASOL" run "$T/hb.inp" --krylov gmres --out "$T/b" --threads 1 2> "$T/b.err" > /dev/null
grep -q "note:" "$T/b.err" && fail "PRECONDITIONER=BJACOBI fell back: $(grep note: "$T/b.err")"
n=$(grep -c "gmres: .* 2000 iterations  not converged: iteration limit" "$T/b.err")
[ "$n" -ge 2 ] || fail "PRECONDITIONER=BJACOBI: $n capped solves in 10 s (want block Jacobi kept after its first)"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --krylov gmres --out "$T/u" --threads 1 --quiet --checkpoint-every 2 || fail "uninterrupted run"
PARASOL_TEST_HOOKS=kill-after=4 OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --krylov gmres --out "$T/k" --threads 1 --quiet --checkpoint-every 2
[ -f "$T/k/checkpoint-00000002.bin" ] || fail "no checkpoint at increment 2"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --krylov gmres --out "$T/k" --threads 1 --quiet --checkpoint-every 2 \
  --restart "$T/k/checkpoint-00000002.bin" || fail "restart"
cmp "$T/u/history-CENTER.csv" "$T/k/history-CENTER.csv" || fail "restarted history differs"
exit 0
