# t436_krylov: the Krylov method (*SOLVER, KRYLOV=; --krylov) and CG's fallback to GMRES.
#  - a wrinkling airbag (gen airbag --n 8 --steps 20, the study's fixed increments) on 2 ranks:
#    the default is CG with block Jacobi (the JSON says "krylov": "cg", no breakdown) and
#    --krylov gmres says "gmres"; the two agree to 1e-6 of the largest deflection (NEWTON TOL);
#  - with every CG solve taken as broken down (PARASOL_TEST_HOOKS=cg-breakdown) each is
#    solved again by GMRES from zero: the histories are --krylov gmres's byte for byte, as
#    many breakdowns as solves, and CG's iterations counted on top of GMRES's;
#  - with amg the default is GMRES, and KRYLOV=GMRES in the deck is what --krylov cg overrides;
#  - KRYLOV=BICG in a deck is a deck error with its line, --krylov bicg a usage error (64).
. tests/lib/common.sh
. tests/lib/hist_cmp.sh
"$PARASOL" gen airbag --n 8 --steps 20 --print 1 > "$T/a.inp" || fail "gen airbag"
krylov() { tr -d '\n ' < "$1" | sed -n 's/.*"krylov":"\([a-z]*\)".*/\1/p'; }
calls() { tr -d '\n ' < "$1" | sed -n 's/.*"name":"GMRESsolver","calls":\([0-9]*\).*/\1/p'; }
for r in cg:"" gmres:"--krylov gmres" hook:""; do
  name=${r%%:*}; opt=${r#*:}
  hooks=; [ "$name" = hook ] && hooks=cg-breakdown
  # shellcheck disable=SC2086
  PARASOL_TEST_HOOKS=$hooks OMP_NUM_THREADS=1 timeout 120 mpirun -np 2 "$PARASOL" run "$T/a.inp" $opt --out "$T/$name" \
    --quiet --timing-json "$T/$name.json" || fail "$name run failed"
done
[ "$(krylov "$T/cg.json")" = cg ] || fail "default: krylov '$(krylov "$T/cg.json")', want cg"
[ "$(krylov "$T/gmres.json")" = gmres ] || fail "--krylov gmres: krylov '$(krylov "$T/gmres.json")'"
[ "$(json_count "$T/cg.json" cg_breakdowns)" = 0 ] || fail "default: $(json_count "$T/cg.json" cg_breakdowns) CG breakdowns"
r=$(cmp_hist "$T/cg/history-CENTER.csv" "$T/gmres/history-CENTER.csv" 1e-6) || fail "CG and GMRES histories differ: $r"
cmp "$T/hook/history-CENTER.csv" "$T/gmres/history-CENTER.csv" || fail "cg-breakdown: the history is not GMRES's"
[ "$(json_count "$T/hook.json" newton_iterations)" = "$(json_count "$T/gmres.json" newton_iterations)" ] ||
  fail "cg-breakdown: Newton iterations differ from GMRES's"
nb=$(json_count "$T/hook.json" cg_breakdowns); ns=$(calls "$T/hook.json")
[ -n "$nb" ] && [ "$nb" -gt 0 ] && [ "$nb" = "$ns" ] || fail "cg-breakdown: $nb breakdowns for $ns solves"
gh=$(json_count "$T/hook.json" gmres_iterations); gg=$(json_count "$T/gmres.json" gmres_iterations)
[ "$gh" -gt "$gg" ] || fail "cg-breakdown: $gh Krylov iterations, not more than GMRES's $gg"
"$PARASOL" gen airbag --n 4 --steps 2 > "$T/s.inp" || fail "gen airbag --n 4"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/s.inp" --precond amg --out "$T/amg" --quiet --timing-json "$T/amg.json" ||
  fail "amg run failed"
[ "$(krylov "$T/amg.json")" = gmres ] || fail "amg: krylov '$(krylov "$T/amg.json")', want gmres"
sed 's/^\*STEP/*SOLVER, KRYLOV=GMRES\n*STEP/' "$T/s.inp" > "$T/g.inp"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/g.inp" --out "$T/dg" --quiet --timing-json "$T/dg.json" || fail "KRYLOV=GMRES run failed"
[ "$(krylov "$T/dg.json")" = gmres ] || fail "KRYLOV=GMRES: krylov '$(krylov "$T/dg.json")'"
OMP_NUM_THREADS=1 "$PARASOL" run "$T/g.inp" --krylov cg --out "$T/dc" --quiet --timing-json "$T/dc.json" || fail "--krylov cg run failed"
[ "$(krylov "$T/dc.json")" = cg ] || fail "--krylov cg over KRYLOV=GMRES: krylov '$(krylov "$T/dc.json")'"
sed 's/^\*STEP/*SOLVER, KRYLOV=BICG\n*STEP/' "$T/s.inp" > "$T/b.inp"
line=$(grep -n '^\*SOLVER, KRYLOV=BICG' "$T/b.inp" | cut -d: -f1)
"$PARASOL" run "$T/b.inp" --out "$T/b" --quiet 2> "$T/b.err" > /dev/null; rc=$?
[ "$rc" = 1 ] || fail "KRYLOV=BICG: exit $rc, want 1"
grep -q "b.inp:$line:.*KRYLOV.*CG or GMRES" "$T/b.err" || fail "KRYLOV=BICG: message '$(cat "$T/b.err")'"
"$PARASOL" run "$T/s.inp" --krylov bicg --out "$T/c" --quiet 2> "$T/c.err" > /dev/null; rc=$?
[ "$rc" = 64 ] || fail "--krylov bicg: exit $rc, want 64"
grep -q "unknown --krylov 'bicg' (cg or gmres)" "$T/c.err" || fail "--krylov bicg: message '$(cat "$T/c.err")'"
exit 0
