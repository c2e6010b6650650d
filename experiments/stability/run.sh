#!/bin/sh
# run.sh: HHT-alpha stability.
#  1. sdof spectrum: spectral radius and period error of the library's HHT step on a linear
#     oscillator vs theory, alpha in ALPHAS  -> results/sdof-ALPHA.csv, rho.png, period.png
#  2. long runs: sdof LONG_STEPS steps at Omega = 0.1 per alpha (energy bounds) and the catenary
#     (CAT_STEPS steps of 0.01 s, alpha -0.1, no damping; bounded mid-span sag) -> results/long.csv
#  3. dt sweep on a small airbag (--n AIRBAG_N, AIRBAG_STEPS steps) at multiples DT_FACTORS of the
#     explicit limit dt_crit = h / sqrt(E/rho) -> results/dt-sweep.csv (exit code, Newton, message)
#   ALPHAS="0 -0.05 -0.1 -0.3" LONG_STEPS=100000 CAT_STEPS=100000 AIRBAG_N=10 AIRBAG_STEPS=10
#   DT_FACTORS="1 3 10 30 100 300"
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/speedup/common.sh"
SDOF=${SDOF:-$root/build/experiments/stability/sdof}
ALPHAS=${ALPHAS:-0 -0.05 -0.1 -0.3}; LONG_STEPS=${LONG_STEPS:-100000}; CAT_STEPS=${CAT_STEPS:-100000}
AIRBAG_N=${AIRBAG_N:-10}; AIRBAG_STEPS=${AIRBAG_STEPS:-10}; DT_FACTORS=${DT_FACTORS:-1 3 10 30 100 300}
OUT=${OUT:-$here/results}
[ -x "$SDOF" ] || make -C "$root" build/experiments/stability/sdof >/dev/null
mkdir -p "$OUT"; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# 1. spectrum
for a in $ALPHAS; do "$SDOF" spectrum --alpha "$a" > "$OUT/sdof$a.csv"; done
# 2a. long sdof runs
echo "model,alpha,Omega_or_dt,steps,E0_or_sag0,end,min,max,end_over_start,theory,cpu_s" > "$OUT/long.csv"
for a in $ALPHAS; do
  t0=$(date +%s.%N)
  "$SDOF" long --alpha "$a" --steps "$LONG_STEPS" --Omega 0.1 | tail -1 | \
    awk -F, -v t0="$t0" -v t1="$(date +%s.%N)" '{ printf "sdof,%s,%s,%s,%s,%s,%s,%s,%s,%s,\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }' >> "$OUT/long.csv"
done
# 2b. long catenary run: alpha -0.1, no damping, mid-span node history
if [ "$CAT_STEPS" -gt 0 ]; then
  "$PARASOL" gen catenary --steps "$CAT_STEPS" --dt 0.01 --damping 0 --alpha -0.1 --print 100 > "$tmp/cat.inp"
  prun 1 1 "$tmp/cat.inp" --out "$tmp/cat" --quiet --timing-json "$tmp/cat.json" > "$tmp/cat.log" 2>&1 || { tail -3 "$tmp/cat.log" >&2; }
  # node 11 = nset MID: u3 over time; bounded = max |u3 - u3(first)| stays O(initial sag change)
  awk -F, '$2 == 11 { print $1 "," $5 }' "$tmp/cat/history-CHAIN.csv" > "$OUT/catenary-mid.csv"
  awk -F, -v n="$CAT_STEPS" -v cpu="$(jphase "$tmp/cat.json" Total cpu_max)" '
    NR == 1 { s0 = $2; mn = $2; mx = $2 } { if ($2 < mn) mn = $2; if ($2 > mx) mx = $2; e = $2 }
    END { printf "catenary_mid_u3,-0.1,0.01,%d,%.9g,%.9g,%.9g,%.9g,%.6g,,%s\n", n, s0, e, mn, mx, e / s0, cpu }' \
    "$OUT/catenary-mid.csv" >> "$OUT/long.csv"
fi
# 3. dt sweep on the small airbag
E=206842718.79505083; RHO=9.611078024376082
dtc=$(awk -v n="$AIRBAG_N" -v E=$E -v r=$RHO 'BEGIN { printf "%.6g", (0.3048 / n) / sqrt(E / r) }')
echo "factor,dt_s,dt_crit_s,steps,exit_code,newton,gmres,cutbacks,u3_center_end,cpu_s,message" > "$OUT/dt-sweep.csv"
for f in $DT_FACTORS; do
  dt=$(awk -v f="$f" -v c="$dtc" 'BEGIN { printf "%.6g", f * c }')
  "$PARASOL" gen airbag --n "$AIRBAG_N" --steps "$AIRBAG_STEPS" --dt "$dt" --print 1 > "$tmp/ab.inp"
  rm -f "$tmp/ab.json"; set +e
  prun 1 1 "$tmp/ab.inp" --out "$tmp/ab-$f" --quiet --timing-json "$tmp/ab.json" > "$tmp/ab.log" 2>&1; rc=$?; set -e
  msg=$(grep -v '^ *$' "$tmp/ab.log" | tail -1 | tr ',"' ';\047' | cut -c1-200)
  if [ -s "$tmp/ab.json" ]; then nw=$(jcount "$tmp/ab.json" newton_iterations); gm=$(jcount "$tmp/ab.json" gmres_iterations)
    cb=$(jcount "$tmp/ab.json" cutbacks); cpu=$(jphase "$tmp/ab.json" Total cpu_max); else nw=; gm=; cb=; cpu=; fi
  u3=$(tail -1 "$tmp/ab-$f/history-CENTER.csv" 2>/dev/null | cut -d, -f5)
  echo "$f,$dt,$dtc,$AIRBAG_STEPS,$rc,$nw,$gm,$cb,$u3,$cpu,\"$msg\"" >> "$OUT/dt-sweep.csv"
done
column -s, -t < "$OUT/long.csv"; cat "$OUT/dt-sweep.csv"
command -v gnuplot >/dev/null 2>&1 || exit 0
plots=""; for a in $ALPHAS; do plots="$plots'$OUT/sdof$a.csv' skip 1 using 2:3 with lines title 'alpha=$a theory', '' skip 1 using 2:4 with points pt 6 title 'alpha=$a measured (library step map)', "; done
ploth=""; for a in $ALPHAS; do ploth="$ploth'$OUT/sdof$a.csv' skip 1 using 2:6 with lines title 'alpha=$a theory', '' skip 1 using 2:7 with points pt 6 title 'measured, step map', '' skip 1 using 2:8 with points pt 2 title 'measured, time history', "; done
gnuplot <<G
set terminal pngcairo size 900,600 noenhanced; set datafile separator ','; set grid; set logscale x
set output '$here/rho.png'; set xlabel 'Omega = omega dt'; set ylabel 'spectral radius'; set key bottom left font ',8'
set title 'HHT-alpha spectral radius (linear oscillator)'
plot ${plots%, }
set output '$here/period.png'; set logscale y; set ylabel 'relative period error Tbar/T - 1'; set key top left font ',8'
set title 'HHT-alpha period error (linear oscillator)'; set xrange [0.01:2]
plot ${ploth%, }
G
