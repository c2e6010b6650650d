# t427_energy: OUT/energy.csv closes the energy balance KE + W_int + W_damp - W_ext - KE_0.
#  - the hanging chain (gen catenary, gravity, damping, tension-only cables) with Newmark's
#    alpha = 0: |balance| <= 1e-6 (NEWTON TOL) of the external work at every row (the trapezoidal works are
#    exact for the method's average acceleration), and at rest the work of gravity is all
#    stored or dissipated (W_int + W_damp = W_ext, to 1e-6);
#  - with HHT alpha = -0.1 the balance is negative (the method's numerical dissipation) and
#    bounded (|balance| < 5 % of W_ext);
#  - a free oscillator (a mass on an elastic bar, no damping, no loads): KE + W_int = KE_0 to 1e-8.
. tests/lib/common.sh
"$PARASOL" gen catenary > "$T/c.inp" || fail "gen catenary"
sed 's/^\*DYNAMIC, ALPHA=[-0-9.e]*/*DYNAMIC, ALPHA=0/' "$T/c.inp" > "$T/c0.inp"
"$PARASOL" run "$T/c0.inp" --quiet --out "$T/c0" || fail "catenary alpha 0"
E="$T/c0/energy.csv"
head -n 1 "$E" | grep -qx "time,kinetic,internal,external,damping,balance" || fail "energy.csv header: $(head -n 1 "$E")"
awk -F, 'NR > 1 { b = $6 < 0 ? -$6 : $6; if (b > 1e-6 * $4 + 1e-300 && $4 > 0) { print "row " NR ": balance " $6 " of " $4; exit 1 }
                  last = $0; ke = $2; wi = $3; we = $4; wd = $5; n++ }
  END { if (n < 100) { print "rows " n; exit 1 }
        d = wi + wd - we; if (d < 0) d = -d; if (d > 1e-6 * we) { print "at rest: W_int + W_damp - W_ext = " d; exit 1 } }' "$E" ||
  fail "catenary (alpha 0) balance"
sed 's/^\*DYNAMIC, ALPHA=[-0-9.e]*/*DYNAMIC, ALPHA=-0.1/' "$T/c.inp" > "$T/c1.inp"
"$PARASOL" run "$T/c1.inp" --quiet --out "$T/c1" || fail "catenary alpha -0.1"
tail -n 1 "$T/c1/energy.csv" | awk -F, '{ if (!($6 < 0 && -$6 < 0.05 * $4)) { print "balance " $6 " of " $4; exit 1 } }' ||
  fail "HHT -0.1: the balance is not a small dissipation"
{ oscillator_model; printf '*STEP\n*DYNAMIC, ALPHA=0, DIRECT\n0.001, 0.2\n*NODE PRINT, NSET=END, FREQUENCY=10\nU\n*END STEP\n'; } > "$T/o.inp"
"$PARASOL" run "$T/o.inp" --quiet --out "$T/o" || fail "oscillator run"
awk -F, 'NR > 1 { s = $2 + $3; d = s - 0.5; if (d < 0) d = -d; if (d > 1e-8 * 0.5 || $4 != 0 || $5 != 0) { print "row " NR ": " $0; exit 1 } n++ }
  END { exit n != 200 }' "$T/o/energy.csv" || fail "oscillator: KE + W_int != KE_0"
exit 0
