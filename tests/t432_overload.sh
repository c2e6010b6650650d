# t432_overload: loads a solution cannot follow end with exit 2 and a reason, quickly, not with
# a crawl or a collapsed answer (issue 24's minor list):
#  - static Hencky disc at p = 1e12 Pa (gen hencky --n 4): once crawled on at the cut-back
#    increment with an ETA of 16 h; now Newton's cut-backs run out within seconds: exit 2 with
#    "did not converge after N cut-backs" and the last converged state written, within the
#    60 s guard (timeout's 124 would be the crawl);
#  - the free airbag as a *STATIC step (no inertia: nothing holds its rigid-body motion) once
#    settled into a collapsed zero-volume state with exit 0; now exit 2 with a reason, and no
#    history row past t = 0.
. tests/lib/common.sh
"$PARASOL" gen hencky --n 4 --pressure 1e12 > "$T/h.inp" || fail "gen hencky"
timeout 60 "$PARASOL" run "$T/h.inp" --quiet --out "$T/h" 2> "$T/h.err"; rc=$?
[ "$rc" = 2 ] || fail "Hencky at 1e12 Pa: exit $rc (want 2; 124 = still running after 60 s): $(cat "$T/h.err")"
grep -q "step 1 at t=.*after .* cut-backs .*last converged state written to $T/h/checkpoint-" "$T/h.err" ||
  fail "Hencky at 1e12 Pa: reason: $(cat "$T/h.err")"
"$PARASOL" gen airbag --n 4 --steps 3 --print 1 | sed 's/^\*DYNAMIC, .*/*STATIC/' > "$T/s.inp" || fail "gen airbag"
grep -q '^\*STATIC$' "$T/s.inp" || fail "could not make the airbag's step static"
timeout 60 "$PARASOL" run "$T/s.inp" --quiet --out "$T/s" 2> "$T/s.err"; rc=$?
[ "$rc" = 2 ] || fail "static free airbag: exit $rc (want 2): $(cat "$T/s.err")"
grep -q "step 1 at t=0: .* after .* cut-backs" "$T/s.err" || fail "static free airbag: reason: $(cat "$T/s.err")"
awk -F, 'NR > 1 && $1 > 0 { print "row past t = 0: " $0; exit 1 }' "$T/s/history-CENTER.csv" ||
  fail "static free airbag: a row was written"
exit 0
