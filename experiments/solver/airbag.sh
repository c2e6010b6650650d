#!/bin/sh
# airbag.sh: whole-run preconditioner comparison on the study's airbag (docs/SOLVER.md,
# "Tuning on the airbag"). One line per configuration: increments, cut-backs, Newton and
# GMRES iterations, AMG set-ups, preconditioner / set-up / GMRES / total CPU seconds.
#   experiments/solver/airbag.sh [n] [steps] [forcing]     (defaults 20 30 ew)
#   CONFIGS=file: lines "label VAR=value ..." (environment of one run; default: the table's rows)
# Writes results/airbag_n<n>_s<steps>_<forcing>.txt. CPU seconds from parasol's timing table
# (process CPU, 1 rank x 1 thread); on this shared 2-core machine repeat and compare CPU, not wall.
set -e
cd "$(dirname "$0")/../.."
BIN=${BIN:-build/parasol}
n=${1:-20}; steps=${2:-30}; forcing=${3:-ew}
out=experiments/solver/results; mkdir -p "$out"
tmp=$(mktemp -d)
"$BIN" gen airbag --n "$n" --steps "$steps" > "$tmp/ab.inp"
if [ -z "$CONFIGS" ]; then
  CONFIGS=$tmp/configs
  cat > "$CONFIGS" <<'EOC'
default PARASOL_X=1
always PARASOL_AMG_REBUILD=always
old-default PARASOL_AMG_RELAX=8 PARASOL_AMG_AGG=0 PARASOL_AMG_PROBE=1
relax8 PARASOL_AMG_RELAX=8
agg0 PARASOL_AMG_AGG=0
cheby PARASOL_AMG_RELAX=16
l1jacobi2 PARASOL_AMG_RELAX=18 PARASOL_AMG_SWEEPS=2
unknown PARASOL_AMG_COARSEN=unknown
ilu0 PARASOL_AMG_KIND=ilu
bjacobi PARASOL_AMG_KIND=bjacobi
lu PARASOL_AMG_KIND=lu
EOC
fi
res="$out/airbag_n${n}_s${steps}_${forcing}.txt"
: > "$res"
while read -r label vars; do
  [ -z "$label" ] && continue
  env $vars OMP_NUM_THREADS=1 "$BIN" run "$tmp/ab.inp" --threads 1 --forcing "$forcing" --out "$tmp/o" --quiet \
    > "$tmp/run.out" 2>/dev/null || true
  awk -v L="$label" '
  /^Counts:/ { for (i = 1; i <= NF; i++) { if ($i == "steps") st = $(i+1); if ($i == "Newton" && $(i+1) == "iterations") nw = $(i+2);
               if ($i == "GMRES" && !gm) gm = $(i+2); if ($i == "set-ups") su = $(i+1); if ($i == "cut-backs") cb = $(i+1) } }
  /^  preconditioner apply/ { pc = $4; pcc = $3 }
  /^  AMG set-up/ { sc = $4 }
  /^GMRES solver/ { gs = $4 }
  /^Total/ { tot = $4 }
  END { gsub(",", "", nw); gsub(",", "", gm); gsub(",", "", su); gsub(",", "", st); gsub(",", "", cb);
        if (nw == 0) { printf "%-16s failed\n", L; exit }
        printf "%-16s inc %s cut %s newton %s gmres %s (%.1f/N) setups %s | prec %.2f s (%.3f ms/apply) setup %.2f s gmres %.2f s | total CPU %.2f s\n",
               L, st, cb, nw, gm, gm / nw, su, pc, 1000 * pc / (pcc ? pcc : 1), sc, gs, tot }' "$tmp/run.out" | tee -a "$res"
done < "$CONFIGS"
rm -rf "$tmp"
