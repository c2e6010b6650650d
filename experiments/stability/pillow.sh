#!/bin/sh
# pillow.sh: does the inflated airbag hold? HHT alpha and dt against the pillow's collapse
# (docs/SCENES.md, docs/EXPERIMENTS.md §stability 5).
#
#   sh experiments/stability/pillow.sh                      # 24x24 bag, 500 steps of the grid below
#   N=50 CASES="-0.1:1e-4 -0.3333333333333333:1e-4" NP=2 sh experiments/stability/pillow.sh
#
# Each case ALPHA:DT runs `gen airbag --n N --alpha ALPHA --dt DT --steps T/DT --print 10 KEYS`
# (KEYS: every other scene key explicit, so the study does not move with the scene's defaults)
# with --precond bjacobi --forcing ew on NP ranks, 1 thread. Per case, from history-CENTER.csv
# (the top centre's u3): its peak, its final value, and the collapse time = the first printed time
# after the peak where u3 < PEAK/2 (empty when the pillow holds); increments, Newton, cut-backs,
# CPU (max over ranks) and wall s, load1 before. -> OUT/pillow-nN.csv
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/speedup/common.sh"
N=${N:-24}; NP=${NP:-1}; T=${T:-0.05}
CASES=${CASES:--0.1:1e-4 -0.2:1e-4 -0.3333333333333333:1e-4 -0.1:5e-5}
KEYS=${KEYS:---side 0.3048 --pressure 23.94012949016792 --ramp 0 --thickness 3.048e-05 --E 206842718.79505083 --nu 0.3 --density 9.611078024376082 --damping 2000 --wrinkle 1 --prestress 0 --output-frequency 0}
OUT=${OUT:-$here/results}
mkdir -p "$OUT"; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
commit=${PARASOL_COMMIT:-$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)}
csv=$OUT/pillow-n$N.csv
echo "n,ranks,alpha,dt_s,steps,exit_code,u3_peak,u3_final,collapse_t,increments,newton,cutbacks,cpu_s,wall_s,load1,commit" > "$csv"
for c in $CASES; do
  a=${c%%:*}; dt=${c#*:}
  steps=$(awk -v T="$T" -v d="$dt" 'BEGIN { printf "%d", T / d + 0.5 }')
  # shellcheck disable=SC2086
  "$PARASOL" gen airbag --n "$N" --alpha "$a" --dt "$dt" --steps "$steps" --print 10 $KEYS > "$tmp/ab.inp"
  rm -rf "$tmp/o" "$tmp/ab.json"; ld=$(load1); set +e
  prun "$NP" 1 "$tmp/ab.inp" --out "$tmp/o" --precond bjacobi --forcing ew --quiet --timing-json "$tmp/ab.json" > "$tmp/log" 2>&1
  rc=$?; set -e
  if [ -s "$tmp/ab.json" ]; then inc=$(jcount "$tmp/ab.json" steps); nw=$(jcount "$tmp/ab.json" newton_iterations)
    cb=$(jcount "$tmp/ab.json" cutbacks); cpu=$(jphase "$tmp/ab.json" Total cpu_max); wl=$(jphase "$tmp/ab.json" Total wall_max)
  else inc=; nw=; cb=; cpu=; wl=; fi
  # the top centre is the larger node id of nset CENTER
  stats=$(awk -F, 'NR == 1 { next }
    { if (!($2 in seen)) { seen[$2] = 1; if ($2 + 0 > top + 0) top = $2 } }
    { t[NR] = $1; id[NR] = $2; z[NR] = $5; n = NR }
    END { for (i = 2; i <= n; i++) if (id[i] == top) {
            if (z[i] > pk) { pk = z[i]; ip = i }
            fin = z[i] }
          for (i = ip; i <= n; i++) if (id[i] == top && z[i] < 0.5 * pk) { ct = t[i]; break }
          printf "%.6g,%.6g,%s", pk, fin, ct }' "$tmp/o/history-CENTER.csv" 2>/dev/null || echo ",,")
  echo "$N,$NP,$a,$dt,$steps,$rc,$stats,$inc,$nw,$cb,$cpu,$wl,$ld,$commit" >> "$csv"
  tail -1 "$csv"
done
column -s, -t < "$csv"
