#!/bin/sh
# run.sh: the study's Table 2 — per-phase CPU seconds and shares of one airbag run, beside the
# study's (8 processors, SGI Origin 2000). Writes results/table2.csv, results/table2.txt, table2.png.
#   N=50 STEPS=500 (the study's airbag; defaults)  RANKS=1 THREADS=1 PRECOND=amg
#   EXTRA="--balance block ..." more `parasol run` options
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/speedup/common.sh"
N=${N:-50}; STEPS=${STEPS:-500}; RANKS=${RANKS:-1}; THREADS=${THREADS:-1}; PRECOND=${PRECOND:-amg}
EXTRA=${EXTRA:-}; OUT=${OUT:-$here/results}
mkdir -p "$OUT"; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$PARASOL" gen airbag --n "$N" --steps "$STEPS" > "$tmp/airbag.inp"
# shellcheck disable=SC2086
prun "$RANKS" "$THREADS" "$tmp/airbag.inp" --out "$tmp/out" --precond "$PRECOND" --quiet \
  --timing-json "$OUT/table2.json" $EXTRA > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
# study's Table 2 (CPU s); FSI setup has no parasol phase
cat > "$tmp/study" <<'T'
FE model setup|0.026966
Communication setup|11.219217
FSI setup|0.826638
Newmark operation|0.413030
Matrices generation and assemblage|2945.135546
GMRES solver|311.803631
Convergence check|8.200840
Input/output|1.111705
Initial acceleration calculation|0.064446
Total|3278.802019
T
jq -r '.phases[] | select(.parent == null) | "\(.name)|\(.cpu_max)|\(.wall_max)"' "$OUT/table2.json" > "$tmp/ours"
awk -F'|' 'NR == FNR { c[$1] = $2; w[$1] = $3; next }
  { s[FNR] = $1; st[FNR] = $2; n = FNR }
  END {
    T = c["Total"]; ST = st[n]
    print "phase,parasol_cpu_s,parasol_share_pct,parasol_wall_s,study_cpu_s,study_share_pct"
    for (i = 1; i <= n; i++) {
      p = s[i]
      if (p in c) printf "%s,%.6f,%.2f,%.6f,%.6f,%.2f\n", p, c[p], 100 * c[p] / T, w[p], st[i], 100 * st[i] / ST
      else printf "%s,,,,%.6f,%.2f\n", p, st[i], 100 * st[i] / ST
    }
  }' "$tmp/ours" "$tmp/study" > "$OUT/table2.csv"
{
  jq -r '"airbag: \(.model.elements) M3D4, \(.model.equations) equations, \(.steps) steps of \(.dt) s; \(.ranks) rank(s) x \(.threads) thread(s), \(.precond), balance \(.strategy); Newton \(.counts.newton_iterations), GMRES \(.counts.gmres_iterations)"' "$OUT/table2.json"
  echo "machine: $(nproc) cores, load average at the end $(cut -d' ' -f1-3 /proc/loadavg)"
  printf '%-36s %14s %8s | %14s %8s\n' phase "parasol CPU s" "%" "study CPU s" "%"
  awk -F, 'NR > 1 { printf "%-36s %14s %8s | %14s %8s\n", $1, ($2 == "" ? "—" : $2), ($3 == "" ? "—" : $3), $5, $6 }' "$OUT/table2.csv"
} > "$OUT/table2.txt"
cat "$OUT/table2.txt"
command -v gnuplot >/dev/null 2>&1 || exit 0
awk -F, 'NR > 1 && $1 != "Total" { printf "\"%s\" %s %s\n", $1, ($3 == "" ? 0 : $3), $6 }' "$OUT/table2.csv" > "$tmp/bars"
gnuplot <<G
set terminal pngcairo size 1000,600 noenhanced; set output '$here/table2.png'
set style data histograms; set style histogram clustered gap 1; set style fill solid 0.8 border -1
set ylabel 'share of total CPU time (%)'; set yrange [0:100]; set grid ytics; set key top right
set xtics rotate by -30 scale 0 font ',9'
set title 'Table 2 shares: parasol (airbag n=$N, $STEPS steps, $RANKS rank(s)) vs study (8 proc., Origin 2000)'
plot '$tmp/bars' using 2:xtic(1) title 'parasol (measured)', '' using 3 title 'study'
G
