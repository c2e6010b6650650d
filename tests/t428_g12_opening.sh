# t428_g12_opening: the first 0.3 s of the G12 opening (gen g12's defaults: automatic increments,
# alpha -1/3) on a coarse canopy (16 gores, 96 M3D9, 288 T3D2), 2 ranks:
#  - it gets there without a cut-back storm: Newton failures (cut-backs) under 5 % of the
#    accepted increments, accuracy rejections under 25 % (the controller at work), at most 5
#    Newton iterations per increment on average (NEWTON TARGET 3: 3.9 measured);
#  - the energy balance holds what the method promises on this violent transient: the internal
#    work is positive (with alpha -0.1 it goes negative: energy pumped into the fabric) and the
#    balance is within 1 % of the external work (-0.18 % measured with the scene's BETA damping
#    and NEWTON TARGET; -3.5 % without BETA, where the snaps' energy goes into HHT's numerical
#    dissipation);
#  - gen g12 --output-frequency n asks for frames every n x --dt of time with automatic
#    increments, every n increments with --auto 0;
#  - the canopy rises: the vent seams are higher than at the start, and stay axisymmetric (the
#    skirt seams' radii within 1 % of their mean, the issue's bound for 6 s; 0.6 % measured on 2 ranks).
. tests/lib/common.sh
"$PARASOL" gen g12 --gores 16 --across 1 --radial 6 --line-elements 4 --steps 300 > "$T/g.inp" || fail "gen g12"
OMP_WAIT_POLICY=PASSIVE mpirun --oversubscribe -np 2 "$PARASOL" run "$T/g.inp" --quiet --out "$T/o" --threads 1 ||
  fail "the opening's first 0.3 s failed"
L="$T/o/increments.csv"
awk -F, 'NR > 1 { if ($8 == "accepted") { n++; it += $5; t = $3 } else if ($8 == "cut-back") c++; else r++ }
  END { if (t < 0.3 - 1e-12) { print "ended at " t; exit 1 }
        if (c > 0.05 * n || r > 0.25 * n) { print c " cut-backs and " r " rejections for " n " increments"; exit 1 }
        if (it > 5 * n) { print it / n " Newton iterations per increment"; exit 1 } }' "$L" || fail "increments"
tail -n 1 "$T/o/energy.csv" | awk -F, '{ if (!($3 > 0)) { print "internal work " $3; exit 1 }
  if ($6 < -0.01 * $4 || $6 > 0.01 * $4) { print "balance " $6 " of external work " $4; exit 1 } }' || fail "energy"
"$PARASOL" gen g12 --output-frequency 50 | grep -qx '\*OUTPUT, TIME INTERVAL=0.05' || fail "gen g12 --output-frequency 50: no TIME INTERVAL=0.05"
"$PARASOL" gen g12 --output-frequency 50 --auto 0 | grep -qx '\*OUTPUT, FREQUENCY=50' || fail "gen g12 --output-frequency 50 --auto 0: no FREQUENCY=50"
awk -F, -v deck="$T/g.inp" '
  BEGIN { while ((getline l < deck) > 0) { if (l ~ /^\*/) { blk = l; continue }
            if (blk ~ /^\*NODE, NSET=ALL/) { split(l, f, ","); X[f[1] + 0] = f[2]; Y[f[1] + 0] = f[3]; Z[f[1] + 0] = f[4] } } }
  FILENAME ~ /SEAMS/ && FNR > 1 { sx[$2] = $3; sy[$2] = $4 }
  FILENAME ~ /VENT/ && FNR > 1 { dz[$2] = $5 }
  END { for (i in dz) { if (!(dz[i] > 0)) { print "vent node " i " did not rise: " dz[i]; exit 1 } }
        for (i in sx) { r[i] = sqrt((X[i] + sx[i]) ^ 2 + (Y[i] + sy[i]) ^ 2); s += r[i]; n++ }
        m = s / n; for (i in r) { e = (r[i] - m) / m; if (e < 0) e = -e; if (e > 1e-2) { print "skirt radius " r[i] " against mean " m; exit 1 } } }' \
  "$T/o/history-SEAMS.csv" "$T/o/history-VENT.csv" || fail "shape"
exit 0
