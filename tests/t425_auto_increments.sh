# t425_auto_increments: automatic increments (*DYNAMIC without DIRECT) on a one-dof oscillator
# (a point mass on an elastic T3D2, axial motion, Newmark alpha = 0 so that every accepted
# state is in equilibrium: a = -N(u)/m with the cable's own SVK law N = EA Eg l / L).
#  - the error column of OUT/increments.csv equals the estimator's formula
#    r = dt^2 (beta - 1/6) |a1 - a0| / (ERROR TOL max(|u1 - u0|, floor)), computed here from the
#    history of u alone (floor = 1e-3 x bounding-box diagonal x sqrt(nodes));
#  - every increment follows the controller: after an accepted one dt' = dt min(2, max(1/4,
#    0.9 r^-1/3)) within [dt_min, dt_max], at most dt (newton > MAX ITER / 2) and at most
#    dt max(1/4, NEWTON TARGET / newton) (newton > NEWTON TARGET; held at dt instead when the
#    last such cut was at newton or newton - 1), with the default target and with NEWTON TARGET=2;
#    after a rejected one (r > 1) the retry has that dt, at most dt;
#  - a start with too large an increment (0.004 s: r = 13) is rejected, and no output holds a rejected state:
#    the history's times are exactly the accepted increments';
#  - bad bounds are deck errors (the corpus has them); the same deck with DIRECT takes the
#    deck's increment every time;
#  - TIME INTERVAL histories of an automatic run land on the interval's multiples exactly;
#  - a run killed after 50 increments and restarted from its checkpoint of increment 40 writes
#    the same history, byte for byte, as the run that went through;
#  - a small automatic airbag (gen airbag --n 8 --auto 1): 1 and 2 threads give the same
#    increments and histories bit for bit, 2 and 3 ranks the same increments and histories within
#    1e-8 of 1 rank's (NEWTON TOL is 1e-6: round-off of the rank count, not the increments)
. tests/lib/common.sh
. tests/lib/hist_cmp.sh
deck() { # $1: *DYNAMIC line, $2: data line, $3: print line; VEL: the tip's initial velocity (1 m/s)
  oscillator_model | sed "s/^2, 1, 1\$/2, 1, ${VEL:-1}/"
  printf '*STEP\n%s\n%s\n%s\nU\n*END STEP\n' "$1" "$2" "$3"
}
TOL=1e-3
# controller DECK_PARAMS TARGET: an automatic run of the oscillator, its estimator and controller
# checked row by row (TARGET: the NEWTON TARGET in force; MAX ITER is 20)
controller() {
  deck "*DYNAMIC, ALPHA=0, ERROR TOL=$TOL$1" "0.004, 0.2, 1e-6, 0.004" "*NODE PRINT, NSET=END, FREQUENCY=1" > "$T/a.inp"
  rm -rf "$T/a"
  "$PARASOL" run "$T/a.inp" --quiet --out "$T/a" || fail "automatic run failed ($1)"
  L="$T/a/increments.csv"; H="$T/a/history-END.csv"
  head -n 1 "$L" | grep -qx "step,increment,time,dt,newton,gmres,error,status" || fail "increments.csv header: $(head -n 1 "$L")"
  grep -q ",rejected$" "$L" || fail "the 0.004 s start was not rejected"
  [ "$(grep -c ',accepted$' "$L")" -eq "$(($(wc -l < "$H") - 1))" ] || fail "history rows != accepted increments"
  # the history's times are the accepted times, in order (no rejected state written)
  grep ',accepted$' "$L" | cut -d, -f3 > "$T/acc"; tail -n +2 "$H" | cut -d, -f1 > "$T/hist"
  cmp -s "$T/acc" "$T/hist" || fail "history times differ from the accepted increments"
  # estimator and controller, row by row; the Newton count is the increments.csv column
  awk -F, -v tol=$TOL -v H="$H" -v target="$2" '
    BEGIN { L = 1; EA = 1e4; m = 1; floor = 1e-3 * 1 * sqrt(2); c = 0.25 - 1.0 / 6;
            u[0] = 0; n = 0; getline line < H
            while ((getline line < H) > 0) { split(line, f, ","); n++; u[n] = f[3] }
            a[0] = 0 }   # at rest at x = L: a0 = 0
    function acc(x,   l, Eg) { l = L + x; Eg = (l * l - L * L) / (2 * L * L); return -EA * Eg * l / L / m }
    function fac(r, nw, cut, target,   f, g) { f = r > 0 ? 0.9 * r ^ (-1.0 / 3) : 2; if (f > 2) f = 2; if (f < 0.25) f = 0.25
      if ((cut || 2 * nw > 20) && f > 1) f = 1
      if (nw > target) { g = target / nw; if (g < 0.25) g = 0.25; if (f > g) f = g }
      return f }
    function clampdt(x) { if (x > 0.004) x = 0.004; if (x < 1e-6) x = 1e-6; return x }
    NR == 1 { next }
    { t = $3; dt = $4; nw = $5; r = $7; st = $8 }
    expect != "" && t < 0.2 * (1 - 1e-12) && dt < 0.2 - tprev - 1e-12 {
      if (abs(dt - expect) > 1e-12 * expect) { printf "row %d: dt %.17g, controller %.17g\n", NR, dt, expect; bad = 1 } }
    st == "accepted" {
      k++; a1 = acc(u[k]); du = u[k] - u[k - 1]; if (du < 0) du = -du
      d = a1 - a[k - 1]; if (d < 0) d = -d
      re = dt * dt * c * d / (tol * (du > floor ? du : floor))
      if (abs(re - r) > 2e-5 * re + 1e-12) { printf "row %d: error %.6e, formula %.6e\n", NR, r, re; bad = 1 }
      # the bound holds (no cut, no growth) when the last cut gave this same count or one less
      tg = target; hold = 0
      if (nw > target) { if (last > 0 && nw >= last && nw <= last + 1) { tg = 1e9; hold = 1 } else { last = nw; slowed++ } } else last = 0
      a[k] = a1; tprev = t; q = fac(r, nw, 0, tg); if (hold && q > 1) q = 1; expect = clampdt(dt * q) }
    st == "rejected" { expect = clampdt(dt * fac(r, nw, 1, target)) }
    function abs(x) { return x < 0 ? -x : x }
    END { if (k < 20) { print "only " k " increments"; bad = 1 }
          if (target == 2 && slowed < 2) { print "NEWTON TARGET=2 bounded only " slowed + 0 " increments"; bad = 1 }
          exit bad }' "$L" || fail "estimator or controller ($1)"
}
controller "" 4                     # the default NEWTON TARGET
# at 30 m/s some increments take 3 Newton iterations (at 1 m/s all take 2): each slows the next
VEL=30; controller ", NEWTON TARGET=2" 2; VEL=1
# DIRECT: the deck's increment, every increment
deck "*DYNAMIC, ALPHA=0, DIRECT" "0.002, 0.2" "*NODE PRINT, NSET=END, FREQUENCY=1" > "$T/d.inp"
"$PARASOL" run "$T/d.inp" --quiet --out "$T/d" || fail "DIRECT run failed"
[ "$(grep -c ',accepted$' "$T/d/increments.csv")" -eq 100 ] || fail "DIRECT: expected 100 increments"
awk -F, 'NR > 1 && (($4 - 0.002) ^ 2 > 1e-24 || $7 != 0) { exit 1 }' "$T/d/increments.csv" || fail "DIRECT: an increment other than 0.002"
# TIME INTERVAL: rows at 0.025, 0.05, ..., 0.2 exactly (increments land on them)
deck "*DYNAMIC, ALPHA=0, ERROR TOL=$TOL" "1e-3, 0.2" "*NODE PRINT, NSET=END, TIME INTERVAL=0.025" > "$T/i.inp"
"$PARASOL" run "$T/i.inp" --quiet --out "$T/i" || fail "TIME INTERVAL run failed"
tail -n +2 "$T/i/history-END.csv" | cut -d, -f1 > "$T/it"
awk '{ k = NR * 0.025; d = $1 - k; if (d < 0) d = -d; if (d > 1e-12) exit 1 } END { exit NR != 8 }' "$T/it" ||
  fail "TIME INTERVAL rows: $(tr '\n' ' ' < "$T/it")"
# kill and restart: the checkpoint carries the next increment, so the restarted run goes on alike
deck "*DYNAMIC, ALPHA=-0.1, ERROR TOL=$TOL" "1e-3, 0.2" "*NODE PRINT, NSET=END, TIME INTERVAL=0.01" > "$T/k.inp"
"$PARASOL" run "$T/k.inp" --quiet --out "$T/k1" --checkpoint-every 20 || fail "restart: the run through"
PARASOL_TEST_HOOKS=kill-after=50 "$PARASOL" run "$T/k.inp" --quiet --out "$T/k2" --checkpoint-every 20 2> /dev/null
[ -f "$T/k2/checkpoint-00000040.bin" ] || fail "restart: no checkpoint of increment 40"
"$PARASOL" run "$T/k.inp" --quiet --out "$T/k2" --checkpoint-every 20 --restart "$T/k2/checkpoint-00000040.bin" ||
  fail "restart: the restarted run"
cmp -s "$T/k1/history-END.csv" "$T/k2/history-END.csv" || fail "restart: histories differ"
# parallel = serial, threads bitwise, with automatic increments
# (with bjacobi: amg, the automatic increments' default, builds a hierarchy that depends on the
# partition, so its solves agree across rank counts to their tolerance only; t420 checks amg)
# (--hourglass 0: the scene's hourglass damping converges this bag in fewer Newton iterations,
# whose last iterates lie closer to NEWTON TOL, so at the default tolerances 3 ranks agree with
# 1 to 4e-6 there, to 1e-15 with tight ones: t437)
"$PARASOL" gen airbag --n 8 --steps 40 --auto 1 --hourglass 0 --print 1 | sed 's/^\*STEP/*SOLVER, PRECONDITIONER=BJACOBI\n*STEP/' > "$T/b.inp" ||
  fail "gen airbag"
export OMP_WAIT_POLICY=PASSIVE
"$PARASOL" run "$T/b.inp" --quiet --out "$T/b1" --threads 1 || fail "airbag 1 thread"
"$PARASOL" run "$T/b.inp" --quiet --out "$T/b1t2" --threads 2 || fail "airbag 2 threads"
cmp -s "$T/b1/history-CENTER.csv" "$T/b1t2/history-CENTER.csv" || fail "1 and 2 threads: histories differ"
cut -d, -f1-4,7,8 "$T/b1/increments.csv" > "$T/i1"; cut -d, -f1-4,7,8 "$T/b1t2/increments.csv" > "$T/i1t2"
cmp -s "$T/i1" "$T/i1t2" || fail "1 and 2 threads: increments differ"
grep -q ',rejected$' "$T/b1/increments.csv" || [ "$(grep -c ',accepted$' "$T/b1/increments.csv")" -ne 40 ] ||
  fail "the automatic airbag took the deck's 40 fixed increments: no automatic control to compare"
for np in 2 3; do
  mpirun --oversubscribe -np $np "$PARASOL" run "$T/b.inp" --quiet --out "$T/b$np" --threads 1 || fail "airbag $np ranks"
  [ "$(grep -c ',accepted$' "$T/b$np/increments.csv")" -eq "$(grep -c ',accepted$' "$T/b1/increments.csv")" ] ||
    fail "$np ranks: a different number of increments"
  cmp_hist "$T/b1/history-CENTER.csv" "$T/b$np/history-CENTER.csv" 1e-8 || fail "$np ranks: history differs from 1 rank"
done
exit 0
