#!/bin/sh
# t424_consistent_mass: *SOLVER, MASS=CONSISTENT (or --mass consistent) against exact
# frequencies, and across rank counts.
#   - A bar: one T3D2, node 1 fixed, node 2 free along x, released with a velocity. It swings
#     at omega^2 = (EA/L)/m with m = rho A L/3 (consistent) or rho A L/2 (lumped). The period
#     from the zero crossings is within 2e-4 of 2 pi/omega for each (Newmark's period error
#     at 400 steps a period is 2e-5; the two differ by 22 %).
#   - A clamped square membrane (8x8 M3D4, prestress s0), released with the velocity of its
#     (1,1) mode. On a uniform bilinear mesh the sampled sine is an exact eigenvector of the
#     discrete problem, with theta = pi/8, k1 = (2 - 2 cos theta)/h, m1 = h (4 + 2 cos theta)/6:
#     omega^2 = 2 (s0/rho) k1/m1 (consistent), 2 (s0/rho) k1 m1/h^2 (lumped). Both half periods
#     within 3e-4 of those (they differ by 2.6 %, and bracket the continuum's sqrt(2) a/c).
#     On 1, 2 and 3 ranks, one Newton iteration per increment (linear at this amplitude: the
#     element matrices carry the consistent mass too).
#   - The mixed cable-membrane-payload deck (tests/t420_mixed.inp: pressure, gravity, line
#     drag), tight tolerances: consistent histories on 2 and 3 ranks agree with 1 rank to 1e-9
#     (bjacobi), jacobi's element-by-element product agrees with bjacobi to 1e-9, and the
#     consistent history differs from the lumped one (by more than 1e-6 of its largest value).
#   - The header says "mass: consistent" and the timing JSON's "mass" is "consistent"; a
#     lumped run says "lumped".
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1
fail=0
err() { echo "t424_consistent_mass: $*"; fail=1; }
. tests/lib/hist_cmp.sh

# first down-crossing of column COL after a positive value, linearly interpolated
crossing() {
  awk -F, -v col="$2" 'NR > 1 { t = $1; u = $col; if (pu > 0 && u <= 0) { printf "%.12g\n", pt + (t - pt) * pu / (pu - u); exit }
                                pt = t; pu = u }' "$1"
}
within() { # value reference tolerance label
  awk -v v="$1" -v r="$2" -v tol="$3" 'BEGIN { d = (v - r) / r; if (d < 0) d = -d; exit !(v != "" && d <= tol) }' ||
    err "$4: $1 against $2 (relative tolerance $3)"
}

# --- the bar ---------------------------------------------------------------------------
awk 'BEGIN {
  E = 2e11; rho = 7800; A = 1e-4; L = 2; pi = atan2(0, -1)
  T = 2 * pi * L * sqrt(rho / (3 * E)); dt = T / 400
  print "*HEADING\naxial bar\n*NODE\n1, 0, 0, 0\n2, 2, 0, 0\n*ELEMENT, TYPE=T3D2, ELSET=BAR\n1, 1, 2"
  print "*NSET, NSET=TIP\n2\n*MATERIAL, NAME=STEEL\n*ELASTIC\n2e11, 0.3\n*DENSITY\n7800"
  print "*SOLID SECTION, ELSET=BAR, MATERIAL=STEEL\n1e-4\n*BOUNDARY\n1, 1, 3\n2, 2, 3"
  print "*INITIAL CONDITIONS, TYPE=VELOCITY\nTIP, 1, 0.01\n*STEP"
  printf "*DYNAMIC, ALPHA=0, DIRECT\n%.17g, %.17g\n", dt, 1.2 * T * sqrt(1.5)
  print "*NODE PRINT, NSET=TIP, FREQUENCY=1\nU\n*END STEP" }' > "$dir/bar.inp"
for ms in consistent lumped; do
  "$PARASOL" run "$dir/bar.inp" --out "$dir/bar-$ms" --quiet --mass $ms > "$dir/bar-$ms.log" 2>&1 ||
    { err "bar $ms: run failed"; cat "$dir/bar-$ms.log"; continue; }
  half=$(crossing "$dir/bar-$ms/history-TIP.csv" 3)
  want=$(awk -v ms=$ms 'BEGIN { E = 2e11; rho = 7800; L = 2; pi = atan2(0, -1)
                         printf "%.12g", pi * L * sqrt(rho / ((ms == "consistent" ? 3 : 2) * E)) }')
  within "$half" "$want" 2e-4 "bar $ms half period"
done

# --- the membrane --------------------------------------------------------------------------
gen_sheet() { # MASS keyword value or empty
  awk -v MASS="$1" 'BEGIN {
    n = 8; a = 1.0; pi = atan2(0, -1); v = 1e-4
    T = sqrt(2) * a / sqrt(1e4 / 1000); dt = T / 200
    print "*HEADING\nsquare membrane, clamped, prestressed: its (1,1) mode\n*NODE"
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) printf "%d, %.17g, %.17g, 0\n", j*(n+1)+i+1, a*i/n, a*j/n
    print "*ELEMENT, TYPE=M3D4, ELSET=SHEET"
    e = 1
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) { p = j*(n+1)+i+1; printf "%d, %d, %d, %d, %d\n", e++, p, p+1, p+n+2, p+n+1 }
    print "*NSET, NSET=EDGE"
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) if (i == 0 || j == 0 || i == n || j == n) print j*(n+1)+i+1
    printf "*NSET, NSET=MID\n%d\n", (n/2)*(n+1)+n/2+1
    print "*MATERIAL, NAME=FILM\n*ELASTIC\n1e6, 0.3\n*DENSITY\n1000"
    print "*MEMBRANE SECTION, ELSET=SHEET, MATERIAL=FILM\n0.001\n*BOUNDARY\nEDGE, 1, 3"
    print "*INITIAL CONDITIONS, TYPE=STRESS\nSHEET, 1e4\n*INITIAL CONDITIONS, TYPE=VELOCITY"
    for (j = 1; j < n; j++) for (i = 1; i < n; i++) printf "%d, 3, %.17g\n", j*(n+1)+i+1, v*sin(pi*i/n)*sin(pi*j/n)
    printf "*STEP\n*DYNAMIC, ALPHA=0, DIRECT\n%.17g, %.17g\n", dt, 0.8 * T
    if (MASS != "") printf "*SOLVER, MASS=%s\n", MASS
    print "*NODE PRINT, NSET=MID, FREQUENCY=1\nU\n*END STEP" }'
}
gen_sheet CONSISTENT > "$dir/sheet-consistent.inp"
gen_sheet "" > "$dir/sheet-lumped.inp"
for ms in consistent lumped; do
  want=$(awk -v ms=$ms 'BEGIN { pi = atan2(0, -1); h = 1 / 8; th = pi / 8; c2 = 1e4 / 1000
                         k1 = (2 - 2 * cos(th)) / h; m1 = h * (4 + 2 * cos(th)) / 6
                         w2 = ms == "consistent" ? 2 * c2 * k1 / m1 : 2 * c2 * k1 * m1 / (h * h)
                         printf "%.12g", pi / sqrt(w2) }')
  for np in 1 2 3; do
    o="$dir/sheet-$ms-$np"
    timeout 60 mpirun --oversubscribe -np $np "$PARASOL" run "$dir/sheet-$ms.inp" --out "$o" --threads 1 \
      --timing-json "$o.json" > "$o.log" 2>&1 || { err "sheet $ms np=$np: run failed"; tail -5 "$o.log"; continue; }
    within "$(crossing "$o/history-MID.csv" 5)" "$want" 3e-4 "sheet $ms np=$np half period"
    grep -q "\"mass\": \"$ms\"" "$o.json" || err "sheet $ms np=$np: timing JSON has no \"mass\": \"$ms\""
    # the problem is linear at this amplitude: an exact tangent (the consistent mass in the
    # element matrices too) converges in one Newton iteration per increment
    nw=$(json_count "$o.json" newton_iterations); st=$(sed -n 's/^  "steps": *\([0-9]*\).*/\1/p' "$o.json")
    [ -n "$nw" ] && [ "$nw" = "$st" ] || err "sheet $ms np=$np: $nw Newton iterations in $st increments"
  done
  if [ $ms = consistent ]; then grep -q "mass: consistent" "$dir/sheet-consistent-1.log" || err "no 'mass: consistent' in the header"
  else grep -q "mass: consistent" "$dir/sheet-lumped-1.log" && err "a lumped run's header says consistent"; fi
done

# --- the mixed deck across ranks -----------------------------------------------------------------
awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12, FORCING=FIXED" }' \
  tests/t420_mixed.inp > "$dir/m.inp"
for run in "bjacobi consistent 1" "bjacobi consistent 2" "bjacobi consistent 3" "jacobi consistent 1" \
           "jacobi consistent 2" "bjacobi lumped 1"; do
  set -- $run
  o="$dir/m-$1-$2-$3"
  timeout 60 mpirun --oversubscribe -np $3 "$PARASOL" run "$dir/m.inp" --out "$o" --quiet --threads 1 \
    --precond $1 --mass $2 > "$o.log" 2>&1 || { err "mixed $run: run failed"; tail -5 "$o.log"; }
done
ref="$dir/m-bjacobi-consistent-1"
ls "$ref"/history-*.csv > /dev/null 2>&1 || err "mixed: no history from the 1-rank consistent run"
for h in "$ref"/history-*.csv; do
  [ -f "$h" ] || continue
  b=$(basename "$h")
  for o in m-bjacobi-consistent-2 m-bjacobi-consistent-3 m-jacobi-consistent-1 m-jacobi-consistent-2; do
    r=$(cmp_hist "$h" "$dir/$o/$b" 1e-9) || err "mixed $o $b differs from bjacobi on 1 rank: $r"
  done
  cmp_hist "$h" "$dir/m-bjacobi-lumped-1/$b" 1e-6 > /dev/null && err "mixed $b: consistent and lumped agree to 1e-6"
done
exit $fail
