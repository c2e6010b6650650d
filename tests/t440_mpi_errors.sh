#!/bin/sh
# t440_mpi_errors: failures under MPI end the whole job cleanly.
#   - a bad deck (tests/decks/bad/area_negative.inp) on 4 ranks: every rank exits by itself with
#     code 1 (each rank runs under a wrapper that records its own exit code and exits 0, so
#     mpirun never kills a rank for us), the FILE:LINE: message is printed exactly once, all
#     within 20 s;
#   - a numerical failure (Hencky with MAX ITER=1, NEWTON TOL=1e-12: Newton cannot converge)
#     on 4 ranks: every rank exits 2, one "did not converge" message;
#   - more ranks than elements (one MASS element on 2 ranks): exit 1 with a message that names
#     the element and rank counts, no crash;
#   - 16 ranks (oversubscribed) on a small airbag (gen airbag --n 4: 32 elements, 2 steps, tight
#     tolerances) complete and agree with the serial run to 1e-9 relative.
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE OMPI_MCA_mpi_yield_when_idle=1
fail=0
err() { echo "t440_mpi_errors: $*"; fail=1; }
tests=$(dirname "$0")

# every_rank NP WANT_RC LABEL args...: run on NP ranks, each rank's own exit code recorded
every_rank() {
  np=$1; want=$2; label=$3; shift 3
  rm -rf "$dir/rc"; mkdir "$dir/rc"
  t0=$(date +%s)
  timeout 20 mpirun --oversubscribe -np "$np" sh -c '"$0" "$@"; echo $? > "'"$dir"'/rc/$OMPI_COMM_WORLD_RANK"; exit 0' \
    "$PARASOL" "$@" > "$dir/$label.out" 2> "$dir/$label.err"
  rc=$?
  [ $rc -eq 124 ] && err "$label: still running after 20 s (hang)"
  [ $(( $(date +%s) - t0 )) -le 20 ] || err "$label: took more than 20 s"
  r=0
  while [ $r -lt "$np" ]; do
    if [ ! -f "$dir/rc/$r" ]; then err "$label: rank $r did not exit by itself"
    elif [ "$(cat "$dir/rc/$r")" != "$want" ]; then err "$label: rank $r exited $(cat "$dir/rc/$r"), want $want"; fi
    r=$((r + 1))
  done
}

# 1. bad deck, 4 ranks
bad="$tests/decks/bad/area_negative.inp"
every_rank 4 1 bad run "$bad" --out "$dir/bad-out" --quiet --threads 1
msg="area_negative.inp:11: cross-section area -0.0001 must be > 0"
n=$(grep -c -F "$msg" "$dir/bad.err")
[ "$n" = 1 ] || { err "bad deck: message '$msg' printed $n times, want once:"; sed 's/^/    /' "$dir/bad.err" | head -20; }
[ -z "$(grep -v -F "$msg" "$dir/bad.err" | grep -i 'parasol')" ] || err "bad deck: extra parasol messages: $(grep -v -F "$msg" "$dir/bad.err")"
[ ! -e "$dir/bad-out/history-N.csv" ] || err "bad deck: wrote a history"

# 2. numerical failure, 4 ranks
"$PARASOL" gen hencky --n 4 | awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-12, MAX ITER=1" }' > "$dir/fail.inp"
every_rank 4 2 numeric run "$dir/fail.inp" --out "$dir/fail-out" --quiet --threads 1
n=$(grep -c "did not converge" "$dir/numeric.err")
[ "$n" = 1 ] || { err "numerical failure: 'did not converge' printed $n times, want once:"; sed 's/^/    /' "$dir/numeric.err" | head -20; }

# 3. more ranks than elements
cat > "$dir/one.inp" <<'EOF'
*HEADING
one payload
*NODE
7, 1.0, 2.0, 3.0
*ELEMENT, TYPE=MASS, ELSET=P
1, 7
*MASS, ELSET=P
2.5
*NSET, NSET=N
7
*STEP
*DYNAMIC
0.01, 0.1
*DLOAD
P, GRAV, 9.81, 0, 0, -1
*NODE PRINT, NSET=N
U
*END STEP
EOF
every_rank 2 1 toomany run "$dir/one.inp" --out "$dir/one-out" --quiet --threads 1
grep -q "1 element.* 2 rank" "$dir/toomany.err" ||
  { err "more ranks than elements: no message naming 1 element and 2 ranks:"; sed 's/^/    /' "$dir/toomany.err" | head; }
grep -qi "signal\|segmentation\|core dumped" "$dir/toomany.err" && err "more ranks than elements: crashed"

# 4. 16 ranks on 32 elements = serial
"$PARASOL" gen airbag --n 4 --steps 2 --print 1 |
  awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-12" }' > "$dir/a.inp"
"$PARASOL" run "$dir/a.inp" --out "$dir/a1" --quiet --threads 1 > "$dir/a1.log" 2>&1 || err "airbag serial run failed"
timeout 120 mpirun --oversubscribe -np 16 "$PARASOL" run "$dir/a.inp" --out "$dir/a16" --quiet --threads 1 > "$dir/a16.log" 2>&1
rc=$?
if [ $rc -ne 0 ]; then err "16 ranks: exit $rc"; tail -5 "$dir/a16.log"
else
  awk -F, 'FNR == 1 { next }
    NR == FNR { t[FNR] = $1; n[FNR] = $2; for (k = 3; k <= 5; k++) { u[FNR, k] = $k; a = $k < 0 ? -$k : $k; if (a > m) m = a }; na = FNR; next }
    { nb = FNR; if (t[FNR] != $1 || n[FNR] != $2) { print "row " FNR " differs in time/node"; exit 1 }
      for (k = 3; k <= 5; k++) { d = u[FNR, k] - $k; if (d < 0) d = -d; if (d > dm) dm = d } }
    END { if (na != nb || na < 2 || !(m > 0)) { print "rows " na " vs " nb ", max |u| " m; exit 1 }
          if (dm > 1e-9 * m) { printf "max |du| %.3e of max |u| %.3e\n", dm, m; exit 1 } }' \
    "$dir/a1/history-CENTER.csv" "$dir/a16/history-CENTER.csv" > "$dir/cmp.txt" || err "16 ranks differ from serial: $(cat "$dir/cmp.txt")"
fi
exit $fail
