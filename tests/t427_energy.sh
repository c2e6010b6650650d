# t427_energy: OUT/energy.csv closes the energy balance KE + W_int + W_damp - W_ext - KE_0.
#  - the hanging chain (gen catenary, gravity, damping, tension-only cables) with Newmark's
#    alpha = 0: |balance| <= 1e-7 of the external work at every row (the trapezoidal works are
#    exact for the method's average acceleration), and at rest the work of gravity is all
#    stored or dissipated (W_int + W_damp = W_ext, to 1e-6);
#  - with HHT alpha = -0.1 the balance is negative (the method's numerical dissipation) and
#    bounded (|balance| < 5 % of W_ext);
#  - a free oscillator (a mass on an elastic bar, no damping, no loads): KE + W_int = KE_0 to 1e-8.
. tests/lib.sh
"$PARASOL" gen catenary > "$T/c.inp" || fail "gen catenary"
sed 's/^\*DYNAMIC, ALPHA=[-0-9.e]*/*DYNAMIC, ALPHA=0/' "$T/c.inp" > "$T/c0.inp"
"$PARASOL" run "$T/c0.inp" --quiet --out "$T/c0" || fail "catenary alpha 0"
E="$T/c0/energy.csv"
head -n 1 "$E" | grep -qx "time,kinetic,internal,external,damping,balance" || fail "energy.csv header: $(head -n 1 "$E")"
awk -F, 'NR > 1 { b = $6 < 0 ? -$6 : $6; if (b > 1e-7 * $4 + 1e-300 && $4 > 0) { print "row " NR ": balance " $6 " of " $4; exit 1 }
                  last = $0; ke = $2; wi = $3; we = $4; wd = $5; n++ }
  END { if (n < 100) { print "rows " n; exit 1 }
        d = wi + wd - we; if (d < 0) d = -d; if (d > 1e-6 * we) { print "at rest: W_int + W_damp - W_ext = " d; exit 1 } }' "$E" ||
  fail "catenary (alpha 0) balance"
sed 's/^\*DYNAMIC, ALPHA=[-0-9.e]*/*DYNAMIC, ALPHA=-0.1/' "$T/c.inp" > "$T/c1.inp"
"$PARASOL" run "$T/c1.inp" --quiet --out "$T/c1" || fail "catenary alpha -0.1"
tail -n 1 "$T/c1/energy.csv" | awk -F, '{ if (!($6 < 0 && -$6 < 0.05 * $4)) { print "balance " $6 " of " $4; exit 1 } }' ||
  fail "HHT -0.1: the balance is not a small dissipation"
cat > "$T/o.inp" <<'EOF2'
*NODE
1, 0, 0, 0
2, 1, 0, 0
*ELEMENT, TYPE=T3D2, ELSET=BAR
1, 1, 2
*ELEMENT, TYPE=MASS, ELSET=TIP
2, 2
*NSET, NSET=END
2
*MATERIAL, NAME=STEEL
*ELASTIC
1e4, 0
*SOLID SECTION, ELSET=BAR, MATERIAL=STEEL
1
*MASS, ELSET=TIP
1
*BOUNDARY
1, 1, 3
2, 2, 3
*INITIAL CONDITIONS, TYPE=VELOCITY
2, 1, 1
*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-13
*STEP
*DYNAMIC, ALPHA=0, DIRECT
0.001, 0.2
*NODE PRINT, NSET=END, FREQUENCY=10
U
*END STEP
EOF2
"$PARASOL" run "$T/o.inp" --quiet --out "$T/o" || fail "oscillator run"
awk -F, 'NR > 1 { s = $2 + $3; d = s - 0.5; if (d < 0) d = -d; if (d > 1e-8 * 0.5 || $4 != 0 || $5 != 0) { print "row " NR ": " $0; exit 1 } n++ }
  END { exit n != 200 }' "$T/o/energy.csv" || fail "oscillator: KE + W_int != KE_0"
exit 0
