# t442_cli_bounds: command-line values at their limits (issue 24 items 8 and 12 and the
# minor list): an --out path of 1005 characters is refused before anything is written
# (a 1024-byte buffer cut it: history-CENTER.cs), one of 880 writes its full file names;
# --threads 1000000000 is refused with the range; an oversubscription warning says
# "warning:" once; `parasol run /dev/zero` stops at the first byte (it read 2 GiB first).
. tests/lib/common.sh
"$PARASOL" gen airbag --n 2 --steps 2 --print 1 > "$T/a.inp" || fail "gen"
deep() { # a path under $T of exactly $1 characters, in components of at most 200
  p="$T"
  while [ $((${#p} + 201)) -lt "$1" ]; do p="$p/$(printf '%0200d' 0)"; done
  n=$(($1 - ${#p} - 1))
  echo "$p/$(printf '%0*d' "$n" 0)"
}
long=$(deep 1005)
[ ${#long} -eq 1005 ] || fail "could not make a 1005-character path (${#long})"
"$PARASOL" run "$T/a.inp" --out "$long" --quiet > /dev/null 2> "$T/err"
rc=$?
[ $rc -eq 1 ] || fail "--out of 1005 characters: exit $rc, expected 1"
grep -q -- "--out: the path has 1005 characters; at most 900" "$T/err" || fail "--out of 1005 characters: $(cat "$T/err")"
[ -e "$long" ] && fail "--out of 1005 characters: the directory was made anyway"
ok=$(deep 880)
"$PARASOL" run "$T/a.inp" --out "$ok" --quiet --checkpoint-every 1 > /dev/null 2> "$T/err" || fail "--out of 880 characters: $(cat "$T/err")"
[ -f "$ok/history-CENTER.csv" ] || fail "--out of 880 characters: no history-CENTER.csv ($(ls "$ok"))"
[ -f "$ok/checkpoint-00000002.bin" ] || fail "--out of 880 characters: no checkpoint-00000002.bin ($(ls "$ok"))"
"$PARASOL" run "$T/a.inp" --out "$T/o" --quiet --threads 1000000000 > /dev/null 2> "$T/err" && fail "--threads 1000000000 accepted"
grep -q -- "--threads needs an integer in 1..4096, got '1000000000'" "$T/err" || fail "--threads 1000000000: $(cat "$T/err")"
# more threads than this machine has cores: the topology's warning, once
cores=$(nproc)
OMP_WAIT_POLICY=PASSIVE "$PARASOL" run "$T/a.inp" --out "$T/o" --threads $((cores + 2)) > "$T/out" 2> "$T/err" || fail "--threads $((cores + 2)): $(cat "$T/err")"
grep -q "^  warning: oversubscribed" "$T/out" || fail "no oversubscription warning with $((cores + 2)) threads: $(head -5 "$T/out")"
grep -q "warning: warning" "$T/out" && fail "the warning says 'warning: warning:'"
# a device as the deck
t0=$(date +%s)
timeout 60 "$PARASOL" run /dev/zero --out "$T/z" --quiet > /dev/null 2> "$T/err"
rc=$?; t1=$(date +%s)
[ $rc -eq 1 ] || fail "run /dev/zero: exit $rc, expected 1"
grep -q "/dev/zero:1: byte 0x00 at column 1: a deck is plain text" "$T/err" || fail "run /dev/zero: $(cat "$T/err")"
[ $((t1 - t0)) -le 3 ] || fail "run /dev/zero took $((t1 - t0)) s (it reads the device before refusing it)"
exit 0
