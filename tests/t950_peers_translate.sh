#!/bin/sh
# t950_peers_translate: experiments/peers/peers.py turns generated decks into ccx 2.20 decks
# with the right keywords, element counts and load labels (no ccx needed):
#   - airbag (4x4 per sheet): 32 M3D4 lines, the follower pressure as P2 with parasol's value
#     (parasol's P pushes against the node-order normal, ccx's P2 does; P1 would push along it
#     and P is silently ignored on M3D* elements), *NO COMPRESSION dropped with a comment,
#     *DYNAMIC with parasol's alpha and DIRECT (fixed increments), INC raised above the 500 steps,
#     the *NODE PRINT moved into the step; no real field longer than 20 characters (ccx reads
#     each through an f20.0 format);
#   - hencky (n = 4): 48 elements x 8 integration points of prestress, s11 = s22 = sigma, s33 = 0;
#     the static step with the increment controls;
#   - catenary: the tension-only cable as ccx's TENSION_ONLY user material (2 constants) and the
#     section pointing at it; --tension-only elastic gives *ELASTIC instead;
#   - g12 (small): M3D9 written as M3D8 (8 nodes), line drag dropped with a comment, gravity kept.
# Where ccx is installed (tools/install-deps.sh installs it), ccx reads the translation of every
# scene gen writes (small sizes, two increments) without an *ERROR; the translated Hencky disc (n = 4,
# static) also runs in ccx and its centre deflection must match parasol's within 1 %; so must
# every printed displacement of two small static decks, within 1 % of the deck's largest: a
# membrane patch pulled in its plane and a hanging chain under its weight (measured: ~1e-7).
. "$(dirname "$0")/lib/common.sh"
command -v python3 >/dev/null 2>&1 || { echo "skip: python3 not found"; exit 77; }
PEERS="python3 $(cd "$(dirname "$0")/.." && pwd)/experiments/peers/peers.py"
# block KW FILE: data lines after the first card that starts with KW, up to the next card
block() { awk -v k="$1" 'index($0, k) == 1 { on = 1; next } /^\*/ { on = 0 } on && !/^\*\*/' "$2"; }
# patch_deck: a 1 m square sheet of 4 x 4 M3D4 (E = 1e8 Pa, nu = 0.3, t = 1 mm) clamped along
# x = 0, every z fixed, pulled in its plane at x = 1 by 100 N along x and 20 N along y (edge
# loads lumped to the nodes); static, NLGEOM
patch_deck() {
  awk 'BEGIN { n = 4; printf "*HEADING\nmembrane patch loaded in its plane\n*NODE, NSET=ALL\n"
    for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) printf "%d, %.17g, %.17g, 0\n", j * (n + 1) + i + 1, i / n, j / n
    printf "*ELEMENT, TYPE=M3D4, ELSET=SHEET\n"
    for (j = 0; j < n; j++) for (i = 0; i < n; i++) { a = j * (n + 1) + i + 1; printf "%d, %d, %d, %d, %d\n", ++e, a, a + 1, a + n + 2, a + n + 1 }
    printf "*NSET, NSET=LEFT, GENERATE\n1, %d, %d\n*NSET, NSET=RIGHT, GENERATE\n%d, %d, %d\n", n * (n + 1) + 1, n + 1, n + 1, (n + 1) * (n + 1), n + 1
    printf "*MATERIAL, NAME=FABRIC\n*ELASTIC\n1e8, 0.3\n*DENSITY\n1000\n*MEMBRANE SECTION, ELSET=SHEET, MATERIAL=FABRIC\n0.001\n"
    printf "*BOUNDARY\nLEFT, 1, 3\nALL, 3, 3\n*STEP, NLGEOM\n*STATIC\n0.25, 1\n*CLOAD\n"
    for (j = 0; j <= n; j++) { w = (j == 0 || j == n) ? 0.5 : 1; printf "%d, 1, %.17g\n%d, 2, %.17g\n", (j + 1) * (n + 1), 100 * w / n, (j + 1) * (n + 1), 20 * w / n }
    printf "*NODE PRINT, NSET=RIGHT\nU\n*END STEP\n" }'
}
# chain_deck: gen catenary's 10-segment chain (sagged, stress-free start) as an elastic chain
# (no *NO COMPRESSION: ccx's tension-only law is a user material), static under its weight
chain_deck() {
  "$PARASOL" gen catenary --n 10 | awk '/^\*NO COMPRESSION/ { next }
    /^\*DYNAMIC/ { print "*STATIC"; getline; print "0.1, 1"; next }
    /^\*NODE PRINT/ { print "*NODE PRINT, NSET=CHAIN"; next } { print }'
}

"$PARASOL" gen airbag --n 4 > "$T/a.inp" || fail "gen airbag"
$PEERS translate "$T/a.inp" -o "$T/a.ccx" 2> "$T/a.err" || fail "translate airbag: $(cat "$T/a.err")"
n=$(awk '/^\*ELEMENT, TYPE=M3D4/ { on = 1; next } /^\*/ { on = 0 } on' "$T/a.ccx" | wc -l)
[ "$n" -eq 32 ] || fail "airbag: $n M3D4 lines, expected 32"
grep -q '^BAG, P2, 23.94012949016792$' "$T/a.ccx" || fail "airbag: no 'BAG, P2, 23.94012949016792' load"
grep -Eq '^[^*].*, P1?, ' "$T/a.ccx" && fail "airbag: a P or P1 load label was written"
grep -q '^\*\* peers: dropped \*NO COMPRESSION (membrane wrinkling)' "$T/a.ccx" || fail "airbag: wrinkling not reported as dropped"
grep -q '^\*NO COMPRESSION' "$T/a.ccx" && fail "airbag: *NO COMPRESSION written"
grep -q '^\*DYNAMIC, ALPHA=-0.3333333333333333, DIRECT$' "$T/a.ccx" || fail "airbag: *DYNAMIC line"
grep -q '^1e-4, 0.05$\|^0.0001, 0.05$' "$T/a.ccx" || fail "airbag: increment line"
grep -q '^\*STEP, NLGEOM, INC=10000000$' "$T/a.ccx" || fail "airbag: *STEP line"
awk '/^\*STEP/ { s = 1 } /^\*NODE PRINT, NSET=CENTER, FREQUENCY=10$/ { ok = s } END { exit !ok }' "$T/a.ccx" || fail "airbag: *NODE PRINT not inside the step"
grep -q '^\*DAMPING, ALPHA=2000$' "$T/a.ccx" || fail "airbag: damping"
awk -F', *' '/^\*HEADING/ { h = 1; next } /^\*/ { h = 0 } !h && !/^\*/ { for (i = 1; i <= NF; i++) if (length($i) > 20) { print; exit 1 } }' "$T/a.ccx" > "$T/long" || fail "field over 20 characters: $(cat "$T/long")"
$PEERS translate "$T/a.inp" --increments auto -o "$T/aa.ccx" 2>/dev/null || fail "translate --increments auto"
grep -q '^\*DYNAMIC, ALPHA=-0.3333333333333333$' "$T/aa.ccx" || fail "auto: *DYNAMIC without DIRECT"
grep -q '^0.0001, 0.05, 1e-08, 0.001$' "$T/aa.ccx" || fail "auto: dt0, T, dtmin, dtmax line: $(grep -A1 '^\*DYNAMIC' "$T/aa.ccx" | tail -1)"

"$PARASOL" gen hencky --n 4 > "$T/h.inp" || fail "gen hencky"
$PEERS translate "$T/h.inp" -o "$T/h.ccx" 2>/dev/null || fail "translate hencky"
sig=$(sed -n '/TYPE=STRESS/{n;s/^[^,]*, *\([^ ,]*\).*/\1/p;}' "$T/h.inp")
block '*INITIAL CONDITIONS, TYPE=STRESS' "$T/h.ccx" > "$T/s"
[ "$(wc -l < "$T/s")" -eq 384 ] || fail "hencky: $(wc -l < "$T/s") prestress lines, expected 48 x 8"
awk -F', *' -v s="$sig" 'NF != 8 || ($3 - s) ^ 2 > 1e-12 * s * s || $3 != $4 || $5 != 0 { exit 1 }' "$T/s" || fail "hencky: prestress components (sigma $sig)"
grep -q '^DISC, P2, 10$' "$T/h.ccx" || fail "hencky: 'DISC, P2, 10'"
grep -q '^\*CONTROLS, PARAMETERS=TIME INCREMENTATION$' "$T/h.ccx" || fail "hencky: *CONTROLS"
grep -q '^\*STATIC$' "$T/h.ccx" || fail "hencky: *STATIC"

"$PARASOL" gen catenary > "$T/k.inp" || fail "gen catenary"
$PEERS translate "$T/k.inp" -o "$T/k.ccx" 2>/dev/null || fail "translate catenary"
grep -q '^\*MATERIAL, NAME=TENSION_ONLY_CABLE$' "$T/k.ccx" || fail "catenary: TENSION_ONLY material"
block '*USER MATERIAL, CONSTANTS=2' "$T/k.ccx" | grep -q '^1000000000, 10000.0$\|^1e+09, 10000.0$\|^1000000000, 10000$' || fail "catenary: user constants: $(block '*USER MATERIAL' "$T/k.ccx")"
grep -q '^\*SOLID SECTION, ELSET=CHAIN, MATERIAL=TENSION_ONLY_CABLE$' "$T/k.ccx" || fail "catenary: section"
grep -q '^CHAIN, GRAV, 9.81, 0, 0, -1$' "$T/k.ccx" || fail "catenary: gravity"
$PEERS translate "$T/k.inp" --tension-only elastic -o "$T/ke.ccx" 2>/dev/null || fail "translate --tension-only elastic"
grep -q '^\*SOLID SECTION, ELSET=CHAIN, MATERIAL=CABLE$' "$T/ke.ccx" && grep -q '^\*ELASTIC$' "$T/ke.ccx" || fail "catenary elastic: section/material"

"$PARASOL" gen g12 --gores 8 --across 1 --radial 3 --line-elements 2 --steps 2 > "$T/g.inp" || fail "gen g12"
$PEERS translate "$T/g.inp" -o "$T/g.ccx" 2>/dev/null || fail "translate g12"
awk '/^\*ELEMENT, TYPE=M3D8/ { on = 1; next } /^\*/ { on = 0 } on { n++; if (split($0, f, ",") != 9) bad = 1 } END { exit !(n == 24 && !bad) }' "$T/g.ccx" || fail "g12: 24 M3D8 lines of 8 nodes"
grep -q '^\*\* peers: dropped \*DLOAD DRAG' "$T/g.ccx" || fail "g12: drag not reported as dropped"
grep -Eq '^[^*].*, DRAG' "$T/g.ccx" && fail "g12: a DRAG load was written"
grep -q '^LINES, GRAV' "$T/g.ccx" || fail "g12: line gravity lost"

if command -v ccx >/dev/null 2>&1; then
  OMP_NUM_THREADS=1 "$PARASOL" run "$T/h.inp" --out "$T/hp" --threads 1 --quiet > "$T/hp.log" 2>&1 || fail "parasol hencky"
  mv "$T/h.ccx" "$T/hc.inp"
  (cd "$T" && OMP_NUM_THREADS=1 ccx -i hc > "$T/hc.log" 2>&1) || fail "ccx hencky"
  up=$($PEERS hist "$T/hp/history-CENTER.csv" | cut -d' ' -f5)
  uc=$($PEERS dat "$T/hc.dat" CENTER 2>/dev/null | cut -d' ' -f5)
  [ -n "$uc" ] || fail "ccx hencky: no CENTER displacement ($(grep -m1 ERROR "$T/hc.log"))"
  close "$uc" "$up" 0.01 || fail "hencky: ccx u3 $uc vs parasol $up"
  # every scene gen writes (small sizes, two increments): ccx reads the translation without
  # an *ERROR and finishes the job
  for sc in "airbag --n 2 --steps 2" "airbag-classic --n 2 --steps 2" "catenary --n 4 --steps 2" \
            "hencky --n 2" "g12 --gores 8 --across 1 --radial 3 --line-elements 2 --steps 2"; do
    nm=s-${sc%% *}
    "$PARASOL" gen $sc > "$T/$nm.inp" || fail "gen $sc"
    $PEERS translate "$T/$nm.inp" -o "$T/$nm-c.inp" 2>/dev/null || fail "translate $sc"
    (cd "$T" && OMP_NUM_THREADS=1 ccx -i "$nm-c" > "$T/$nm-c.log" 2>&1) || fail "ccx $sc: exit $?"
    grep -q '\*ERROR' "$T/$nm-c.log" && fail "ccx $sc: $(grep -m1 '\*ERROR' "$T/$nm-c.log")"
    grep -q 'Job finished' "$T/$nm-c.log" || fail "ccx $sc: no 'Job finished' ($(tail -1 "$T/$nm-c.log"))"
  done
  # the two small static decks of the issue, both programs, every printed node's displacement
  # at the step's end within 1 % of the largest displacement component of that deck
  patch_deck > "$T/pa.inp"; chain_deck > "$T/ch.inp"
  for d in pa:RIGHT ch:CHAIN; do
    k=${d%%:*}; set=${d#*:}
    "$PARASOL" run "$T/$k.inp" --out "$T/${k}p" --threads 1 --quiet > "$T/${k}p.log" 2>&1 || fail "parasol $k: $(tail -1 "$T/${k}p.log")"
    $PEERS translate "$T/$k.inp" --tension-only elastic -o "$T/${k}c.inp" 2>/dev/null || fail "translate $k"
    (cd "$T" && OMP_NUM_THREADS=1 ccx -i "${k}c" > "$T/${k}c.log" 2>&1) || fail "ccx $k"
    $PEERS hist "$T/${k}p/history-$set.csv" | awk '$1 == 1' > "$T/${k}p.u"
    $PEERS dat "$T/${k}c.dat" "$set" 2>/dev/null | awk '$1 == 1' > "$T/${k}c.u"
    awk 'NR == FNR { for (c = 3; c <= 5; c++) { p[$2, c] = $c; m = (($c < 0 ? -$c : $c) > m) ? ($c < 0 ? -$c : $c) : m }; np++; next }
         { nc++; for (c = 3; c <= 5; c++) { d = $c - p[$2, c]; if (d < 0) d = -d; if (d > w) w = d } }
         END { if (np < 3 || nc != np || !(m > 0)) { print "nodes: parasol " np ", ccx " nc; exit 1 }
               printf "%.3g", w / m; exit !(w <= 0.01 * m) }' "$T/${k}p.u" "$T/${k}c.u" > "$T/${k}.diff" ||
      fail "$k: ccx and parasol displacements differ: $(cat "$T/${k}.diff") of the largest"
    eval "dif_$k=\$(cat \"\$T/\${k}.diff\")"
  done
  echo "ok (Hencky: ccx u3 $uc, parasol $up; patch and chain: largest difference $dif_pa and $dif_ch of the largest displacement)"
else
  echo "ok (ccx not installed: the ccx runs of the Hencky disc, the membrane patch and the chain are skipped)"
fi
