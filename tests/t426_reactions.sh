# t426_reactions: *NODE PRINT RF, the reaction forces at the fixed dofs.
#  - static: a two-cable V with point loads and gravity, supports at both ends and one dof of
#    the kink fixed: the reactions balance the applied loads (sum RF + sum P = 0) to 1e-8 of the
#    load, per direction; a free dof's RF is exactly 0; the columns follow the data line
#    (RF, U -> u1..u3 then rf1..rf3);
#  - dynamic: the one-dof oscillator of t425 (a mass on a T3D2): the support's reaction at every
#    printed time equals -N(u), the cable's SVK force from the tip's displacement (= m a), to 1e-8.
. tests/lib/common.sh
cat > "$T/v.inp" <<'EOF'
*NODE, NSET=ALL
1, 0, 0, 0
2, 1, 0, -0.2
3, 2, 0, 0
*ELEMENT, TYPE=T3D2, ELSET=C
1, 1, 2
2, 2, 3
*MATERIAL, NAME=L
*ELASTIC
1000, 0.3
*DENSITY
7
*NO COMPRESSION
*SOLID SECTION, ELSET=C, MATERIAL=L
1.0
*BOUNDARY
1, 1, 3
3, 1, 3
2, 2, 2
*SOLVER, NEWTON TOL=1e-12, GMRES TOL=1e-14
*STEP
*STATIC
0.25, 1
*CLOAD
2, 3, -1000
2, 1, 900
*DLOAD
C, GRAV, 9.81, 0, 0, -1
*NODE PRINT, NSET=ALL
RF, U
*END STEP
EOF
"$PARASOL" run "$T/v.inp" --quiet --out "$T/v" || fail "static run failed"
H="$T/v/history-ALL.csv"
head -n 1 "$H" | grep -qx "time,node,u1,u2,u3,rf1,rf2,rf3" || fail "columns: $(head -n 1 "$H")"
# total cable mass 7 * (2 * sqrt(1.04)) kg, all of it under gravity; loads (900, 0, -1000 - m g)
awk -F, 'NR > 1 && $1 == 1 { for (c = 1; c <= 3; c++) s[c] += $(5 + c); if ($2 == 2) { k1 = $6; k3 = $8 } }
  END { W = 7 * 2 * sqrt(1.04) * 9.81; P[1] = 900; P[2] = 0; P[3] = -1000 - W
        for (c = 1; c <= 3; c++) { d = s[c] + P[c]; if (d < 0) d = -d
          if (d > 1e-8 * 1000) { printf "direction %d: sum RF %.17g, load %.17g\n", c, s[c], P[c]; exit 1 } }
        if (k1 != 0 || k3 != 0) { printf "free dofs of the kink: RF %g %g\n", k1, k3; exit 1 } }' "$H" ||
  fail "static reactions do not balance the loads"
# dynamic: the support of a mass on a bar
{ oscillator_model; printf '*STEP\n*DYNAMIC, ALPHA=0, DIRECT\n0.001, 0.1\n*NODE PRINT, NSET=ALL, FREQUENCY=5\nU, RF\n*END STEP\n'; } > "$T/o.inp"
"$PARASOL" run "$T/o.inp" --quiet --out "$T/o" || fail "dynamic run failed"
awk -F, 'NR > 1 && $2 == 2 { l = 1 + $3; Eg = (l * l - 1) / 2; N[$1] = 1e4 * Eg * l; n++ }
  NR > 1 && $2 == 1 { R[$1] = $6 }
  END { if (n < 20) { print "only " n " rows"; exit 1 }
        for (t in N) { d = R[t] + N[t]; if (d < 0) d = -d; s = N[t] < 0 ? -N[t] : N[t]
          if (d > 1e-8 * (s > 1 ? s : 1)) { printf "t %s: RF %.17g, -N %.17g\n", t, R[t], -N[t]; exit 1 } } }' \
  "$T/o/history-ALL.csv" || fail "dynamic reaction != -N(u)"
exit 0
