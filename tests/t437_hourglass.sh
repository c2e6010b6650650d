# t437_hourglass: *DAMPING, HOURGLASS= (the M3D4 hourglass velocity damped, docs/THEORY.md) in runs.
#  - it acts: a small airbag (gen airbag --n 8, 40 steps, Newmark's alpha = 0, tight
#    tolerances) takes a different history with --hourglass 1e5 than with 0;
#  - its dissipation is in energy.csv's damping work: the balance closes to 1e-9 of the
#    external work at every row (alpha = 0's trapezoidal works are exact, as without it);
#  - 1, 2 and 4 threads write byte-identical histories; 2 and 3 ranks agree with 1 to 1e-9 relative;
#  - a static step ignores it: a static Hencky disc with *DENSITY and HOURGLASS= writes the bits
#    of the same deck without HOURGLASS=; on M3D9 elements the reader warns, naming the
#    section's line (only M3D4 has the mode), and an M3D4 deck gets no warning;
#  - it moves no equilibrium: the classic airbag by damped dynamics (gen airbag-classic, 0.15 s)
#    with HOURGLASS=1e5 ends within 0.5 % of the reference 0.2167 m, as without it;
#  - gen airbag writes HOURGLASS=1e5 with --auto 1 and none with fixed increments (the study's).
. tests/lib/common.sh
export OMP_WAIT_POLICY=PASSIVE
tight() { awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED" }' "$1"; }
for h in 0 1e5; do
  "$PARASOL" gen airbag --n 8 --steps 40 --alpha 0 --hourglass $h --print 1 > "$T/g$h.inp" || fail "gen airbag --hourglass $h"
  tight "$T/g$h.inp" > "$T/a$h.inp"
done
grep -q '^\*DAMPING, ALPHA=2000, HOURGLASS=100000$' "$T/a1e5.inp" || fail "--hourglass 1e5: no HOURGLASS= on *DAMPING"
for th in 1 2 4; do
  OMP_NUM_THREADS=$th timeout 120 "$PARASOL" run "$T/a1e5.inp" --out "$T/h$th" --quiet --threads $th || fail "hourglass run, $th threads"
done
timeout 120 "$PARASOL" run "$T/a0.inp" --out "$T/h0" --quiet --threads 1 || fail "run without hourglass"
! cmp -s "$T/h0/history-CENTER.csv" "$T/h1/history-CENTER.csv" || fail "HOURGLASS=1e5 changed nothing"
cmp -s "$T/h1/history-CENTER.csv" "$T/h2/history-CENTER.csv" || fail "2 threads: another history"
cmp -s "$T/h1/history-CENTER.csv" "$T/h4/history-CENTER.csv" || fail "4 threads: another history"
awk -F, 'NR > 1 { b = $6 < 0 ? -$6 : $6; if ($4 > 0 && b > 1e-9 * $4) { print "row " NR ": balance " $6 " of " $4; exit 1 } n++ }
  END { if (n < 40) { print n " rows"; exit 1 } }' "$T/h1/energy.csv" || fail "the energy balance does not close with HOURGLASS"
for np in 2 3; do
  OMP_NUM_THREADS=1 timeout 120 mpirun --oversubscribe -np $np "$PARASOL" run "$T/a1e5.inp" --out "$T/p$np" --quiet --threads 1 ||
    fail "hourglass run on $np ranks"
  awk -F, 'NR == FNR { if (FNR > 1) { for (c = 3; c <= 5; c++) { r[FNR, c] = $c; a = $c < 0 ? -$c : $c; if (a > m) m = a } } n1 = FNR; next }
    FNR > 1 { for (c = 3; c <= 5; c++) { d = $c - r[FNR, c]; if (d < 0) d = -d; if (d > e) e = d } n2 = FNR }
    END { if (n1 != n2 || e > 1e-9 * m) { printf "rows %d / %d, max difference %.3e of %.3e\n", n1, n2, e, m; exit 1 } }' \
    "$T/h1/history-CENTER.csv" "$T/p$np/history-CENTER.csv" || fail "$np ranks against 1"
done

# static: ignored
"$PARASOL" gen hencky --n 4 > "$T/k.inp" || fail "gen hencky"
grep -qi '^\*STATIC' "$T/k.inp" || fail "gen hencky is not static"
awk '{ print } toupper($0) ~ /^\*ELASTIC/ { getline; print; print "*DENSITY"; print "1000" }' "$T/k.inp" > "$T/k0.inp"
awk '{ print } toupper($0) ~ /^\*DENSITY/ { getline; print; print "*DAMPING, HOURGLASS=1e5" }' "$T/k0.inp" > "$T/k1.inp"
grep -q '^\*DAMPING, HOURGLASS=1e5$' "$T/k1.inp" || fail "hencky deck: no HOURGLASS line"
for k in k0 k1; do timeout 120 "$PARASOL" run "$T/$k.inp" --out "$T/$k" --quiet --threads 1 || fail "hencky $k"; done
for f in "$T"/k0/history-*.csv; do cmp -s "$f" "$T/k1/$(basename "$f")" || fail "static: HOURGLASS changed $(basename "$f")"; done
# other membrane types: a warning naming the section's line and what is not damped
timeout 120 "$PARASOL" run "$T/k1.inp" --out "$T/k1w" --quiet --threads 1 2> "$T/k1.err" || fail "hencky k1 again"
! grep -q "HOURGLASS" "$T/k1.err" || fail "an M3D4 deck warned: $(cat "$T/k1.err")"
"$PARASOL" gen hencky --n 4 --type M3D9 > "$T/q.inp" || fail "gen hencky M3D9"
awk '{ print } toupper($0) ~ /^\*ELASTIC/ { getline; print; print "*DENSITY"; print "1000"; print "*DAMPING, HOURGLASS=1e5" }' "$T/q.inp" > "$T/q1.inp"
sl=$(grep -n '^\*MEMBRANE SECTION' "$T/q1.inp" | head -n 1 | cut -d: -f1)
timeout 120 "$PARASOL" run "$T/q1.inp" --out "$T/q1" --quiet --threads 1 2> "$T/q1.err" || fail "hencky M3D9 with HOURGLASS"
grep -q "^parasol: warning: $T/q1.inp:$sl: material '.*' has \*DAMPING, HOURGLASS=, which damps M3D4 elements only: [0-9]* M3D9 element" "$T/q1.err" ||
  fail "M3D9 with HOURGLASS: no warning at line $sl: $(cat "$T/q1.err")"

# the classic airbag's equilibrium
"$PARASOL" gen airbag-classic > "$T/c.inp" || fail "gen airbag-classic"
sed 's/^\*DAMPING, ALPHA=\([0-9.e+-]*\)$/*DAMPING, ALPHA=\1, HOURGLASS=1e5/' "$T/c.inp" > "$T/ch.inp"
grep -q 'HOURGLASS=1e5' "$T/ch.inp" || fail "classic deck: no HOURGLASS line"
timeout 120 "$PARASOL" run "$T/ch.inp" --out "$T/ch" --quiet --threads 1 || fail "classic airbag with HOURGLASS"
w=$(tail -n 1 "$T"/ch/history-*.csv | cut -d, -f5)
close "$w" 0.2167 0.005 || fail "classic airbag with HOURGLASS: centre $w m, not within 0.5 % of 0.2167 m"

# the scene's choice
"$PARASOL" gen airbag --auto 1 | grep -q '^\*DAMPING, ALPHA=2000, HOURGLASS=100000$' || fail "gen airbag --auto 1: no HOURGLASS=1e5"
! "$PARASOL" gen airbag | grep -q 'HOURGLASS' || fail "gen airbag (fixed): HOURGLASS written"
exit 0
