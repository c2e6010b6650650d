#!/bin/sh
# twolevel.sh: block Jacobi against block Jacobi + the aggregation coarse space (precond
# twolevel, src/coarse.c) on G12 (10 steps) and the study's airbag (first STEPS steps), with
# the coarse-space variants: aggregate size (PARASOL_COARSE_NODES), modes (3 or 6),
# rebuild rule (lag or every), cycle (add or mult). One row per run: wall and CPU seconds,
# increments, Newton and GMRES iterations, GMRES per Newton iteration, coarse set-ups.
#
#   sh experiments/solver/twolevel.sh              # NP=2, STEPS=20, FORCING=ew
#   NP=1 FORCING=fixed sh experiments/solver/twolevel.sh
#
# Writes OUT/twolevel-<forcing>-np<NP>.txt (default experiments/solver/results/). Wall time
# means something only on an idle machine with NP <= cores.
set -e
root=$(cd "$(dirname "$0")/../.." && pwd)
P=${PARASOL:-$root/build/parasol}
NP=${NP:-2}
STEPS=${STEPS:-20}
FORCING=${FORCING:-ew}
OUT=${OUT:-$root/experiments/solver/results}
mkdir -p "$OUT"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
"$P" gen g12 --steps 10 --auto 0 > "$tmp/g12.inp"
"$P" gen airbag --steps "$STEPS" --print 10 > "$tmp/airbag.inp"
res="$OUT/twolevel-$FORCING-np$NP.txt"
{
  echo "# $(date -u +%Y-%m-%dT%H:%MZ) commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo ?), NP=$NP, --forcing $FORCING, airbag $STEPS steps, load $(cut -d' ' -f1 /proc/loadavg)"
  printf '%-8s %-9s %-34s %8s %8s %5s %7s %8s %6s %7s\n' scene precond variant wall_s cpu_s inc newton gmres gm/N setups
} > "$res"
row() { # scene precond variant env...
  scene=$1 pc=$2 var=$3; shift 3
  env "$@" mpirun --oversubscribe -np "$NP" "$P" run "$tmp/$scene.inp" --threads 1 --out "$tmp/o" --quiet \
    --precond "$pc" --forcing "$FORCING" --timing-json "$tmp/t.json" > "$tmp/log" 2>&1 || { echo "$scene $pc $var: failed" >> "$res"; return 0; }
  jq -r --arg s "$scene" --arg p "$pc" --arg v "$var" '
    def ph(n; f): (.phases[] | select(.name == n) | .[f]) // 0;
    [$s, $p, $v, ph("Total"; "wall_max"), ph("Total"; "cpu_avg"), .counts.steps, .counts.newton_iterations,
     .counts.gmres_iterations, .counts.gmres_per_newton_mean, .counts.coarse_setups] | @tsv' "$tmp/t.json" |
    awk -F'\t' '{ printf "%-8s %-9s %-34s %8.2f %8.2f %5d %7d %8d %6.1f %7d\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, $10 }' >> "$res"
}
for scene in g12 airbag; do
  row $scene bjacobi -
  row $scene twolevel "64 nodes, 6 modes, lag, add"
  row $scene twolevel "64 nodes, 6 modes, every, add" PARASOL_COARSE_REBUILD=every
  row $scene twolevel "64 nodes, 6 modes, every, mult" PARASOL_COARSE_REBUILD=every PARASOL_COARSE_CYCLE=mult
  row $scene twolevel "16 nodes, 6 modes, lag, add" PARASOL_COARSE_NODES=16
  row $scene twolevel "256 nodes, 3 modes, lag, add" PARASOL_COARSE_NODES=256 PARASOL_COARSE_MODES=3
done
cat "$res"
