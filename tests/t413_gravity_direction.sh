# t413_gravity_direction: gravity's direction is normalized without under- or overflow
# (issue 24 item 5): on the small airbag with BAG, GRAV, 9.81 added, the directions
# (0,0,-1e-300), (0,0,-1e300), (0,0,1e-320) (subnormal), (1e200,0,0) and
# (1e308,1e308,1e308) give the histories of (0,0,-1), (0,0,-1), (0,0,1), (1,0,0) and
# (1,1,1), byte for byte, and those differ from the run without gravity (before, the
# squared length under/overflowed and gravity was silently dropped).
. tests/lib/common.sh
"$PARASOL" gen airbag --n 2 --steps 4 --print 1 > "$T/bag.inp" || fail "gen"
grep -q '^BAG, P, ' "$T/bag.inp" || fail "the airbag deck has no 'BAG, P' load line to add gravity after"
run() { # name direction
  if [ -n "$2" ]; then sed "s/^\(BAG, P, .*\)$/\1\nBAG, GRAV, 9.81, $2/" "$T/bag.inp" > "$T/$1.inp"
  else cp "$T/bag.inp" "$T/$1.inp"; fi
  "$PARASOL" run "$T/$1.inp" --out "$T/$1" --quiet --threads 1 > /dev/null 2> "$T/$1.err" || fail "$1: $(cat "$T/$1.err")"
}
run none ""
for pair in "tiny:0, 0, -1e-300:down:0, 0, -1" "big:0, 0, -1e300:down:0, 0, -1" "sub:0, 0, 1e-320:up:0, 0, 1" \
            "x200:1e200, 0, 0:x:1, 0, 0" "all308:1e308, 1e308, 1e308:diag:1, 1, 1"; do
  name=${pair%%:*}; rest=${pair#*:}; dir=${rest%%:*}; rest=${rest#*:}; ref=${rest%%:*}; rdir=${rest#*:}
  [ -d "$T/$ref" ] || run "$ref" "$rdir"
  cmp -s "$T/$ref/history-CENTER.csv" "$T/none/history-CENTER.csv" && fail "$ref ($rdir): gravity changes nothing (the case tests nothing)"
  run "$name" "$dir"
  cmp -s "$T/$name/history-CENTER.csv" "$T/$ref/history-CENTER.csv" \
    || fail "direction ($dir) does not give the history of ($rdir): $(tail -1 "$T/$name/history-CENTER.csv") vs $(tail -1 "$T/$ref/history-CENTER.csv")"
done
exit 0
