#!/bin/sh
# t441_cli_errors: command-line mistakes give one clear "parasol: ..." message on stderr,
# nothing on stdout that looks like a run, and no output directory (or no history in it).
# Usage errors exit 64 and print the command's usage after the message ("usage: parasol run"):
# unknown option, unknown command, option without its value, --threads 0, unknown --precond
# name, unknown --forcing, --product, --tangent and --mass, no deck, a flag given a value
# (--quiet=1). Bad input exits 1 without the usage: an unknown PRECONDITIONER= in a deck
# (FILE:LINE: message), a missing deck file, an unwritable --out (under /proc, and under a
# regular file), an unwritable --timing-json (under a regular file): refused before the run;
# a --restart checkpoint that does not exist: the error, and no timing table or JSON.
# A --timing-json in directories that do not exist yet makes them, as --out does.
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
fail=0
err() { echo "t441_cli_errors: $*"; fail=1; }

"$PARASOL" gen airbag --n 4 --steps 2 > "$dir/a.inp" || { echo "gen airbag failed"; exit 1; }
awk '{ print } toupper($0) ~ /^\*STEP/ { print "*SOLVER, PRECONDITIONER=FOO" }' "$dir/a.inp" > "$dir/badpc.inp"
line=$(grep -n 'PRECONDITIONER=FOO' "$dir/badpc.inp" | cut -d: -f1)
touch "$dir/regular"

# expect LABEL PATTERN OUTDIR args...: exit $want (1 unless set), stderr matches PATTERN
# (grep -E) on exactly one line; the usage follows exactly when the exit is 64
want=1
expect() {
  label=$1; pat=$2; out=$3; shift 3
  timeout 20 "$PARASOL" "$@" > "$dir/stdout" 2> "$dir/stderr"
  rc=$?
  [ $rc -eq $want ] || err "$label: exit $rc, want $want"
  if [ $want -eq 64 ]; then
    grep -q "^usage: parasol" "$dir/stderr" || err "$label: no usage after a usage error"
  else
    grep -q "^usage:" "$dir/stderr" && err "$label: a usage printed for bad input"
  fi
  n=$(grep -c -E -e "$pat" "$dir/stderr")
  [ "$n" = 1 ] || { err "$label: stderr has $n lines matching '$pat', want 1:"; sed 's/^/    /' "$dir/stderr" | head -5; }
  grep -q "^parasol: " "$dir/stderr" || err "$label: message does not start with 'parasol: '"
  grep -q "verification:\|Timing:" "$dir/stdout" && err "$label: stdout looks like a finished run"
  if [ -n "$out" ] && [ -e "$out" ]; then
    ls "$out"/history-*.csv > /dev/null 2>&1 && err "$label: $out holds a history"
  fi
}

want=64
expect "unknown option" "unknown option '--bogus'" "$dir/o1" run "$dir/a.inp" --out "$dir/o1" --bogus
expect "unknown command" "unknown command 'bogus'" "" bogus
expect "--out without value" "--out needs a value" "" run "$dir/a.inp" --out
expect "--threads 0" "--threads .*'0'" "$dir/o2" run "$dir/a.inp" --out "$dir/o2" --threads 0
expect "unknown --precond" "unknown preconditioner 'foo'.*jacobi.*amg" "$dir/o3" run "$dir/a.inp" --out "$dir/o3" --precond foo
expect "unknown --forcing" "unknown --forcing 'bogus'" "$dir/o4" run "$dir/a.inp" --out "$dir/o4" --forcing bogus
expect "unknown --product" "unknown --product 'csr'.*ebe or assembled" "$dir/o4" run "$dir/a.inp" --out "$dir/o4" --product csr
expect "unknown --tangent" "unknown --tangent 'secant'.*fresh, kept or auto" "$dir/o4" run "$dir/a.inp" --out "$dir/o4" --tangent secant
expect "unknown --mass" "unknown --mass 'heavy'.*lumped or consistent" "$dir/o4m" run "$dir/a.inp" --out "$dir/o4m" --mass heavy
expect "no deck" "needs a deck" "" run
expect "a flag with a value" "option --quiet takes no value" "" run "$dir/a.inp" --quiet=1
grep -q "^usage: parasol run" "$dir/stderr" || err "a flag with a value: not run's usage"
want=1
expect "deck PRECONDITIONER=FOO" "badpc.inp:$line: PRECONDITIONER=FOO.*JACOBI.*AMG" "$dir/o5" run "$dir/badpc.inp" --out "$dir/o5"
expect "missing deck" "$dir/none.inp: cannot open" "$dir/o6" run "$dir/none.inp" --out "$dir/o6"
expect "--out under /proc" "cannot write.*'/proc/parasol-t441'" "" run "$dir/a.inp" --out /proc/parasol-t441 --quiet
expect "--out under a file" "cannot write.*regular/sub" "$dir/regular/sub" run "$dir/a.inp" --out "$dir/regular/sub" --quiet
expect "--timing-json under a file" "timing-json $dir/regular/t.json: cannot be written" "$dir/o8" \
  run "$dir/a.inp" --out "$dir/o8" --timing-json "$dir/regular/t.json"
expect "--restart from a missing checkpoint" "cannot read checkpoint $dir/none.bin" "$dir/o9" \
  run "$dir/a.inp" --out "$dir/o9" --restart "$dir/none.bin" --timing-json "$dir/o9.json"
grep -q "^Total" "$dir/stdout" && err "--restart from a missing checkpoint: a timing table was printed"
[ -e "$dir/o9.json" ] && err "--restart from a missing checkpoint: a timing JSON was written"
[ -f "$dir/regular" ] && [ ! -s "$dir/regular" ] || err "--out under a file: the file was changed"
"$PARASOL" run "$dir/a.inp" --out "$dir/o10" --quiet --timing-json="$dir/new/deeper/t.json" > /dev/null 2> "$dir/stderr" ||
  err "--timing-json in directories to be made: $(cat "$dir/stderr")"
[ -s "$dir/new/deeper/t.json" ] || err "--timing-json=$dir/new/deeper/t.json: no file written"
for o in o1 o2 o3 o4 o5 o6 o8; do [ -e "$dir/$o" ] && err "an output directory $o was created for a failed start"; done
exit $fail
