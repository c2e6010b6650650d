#!/bin/sh
# experiments/opening/airbag.sh: the study's airbag (gen airbag, n = 50, 0.05 s) with fixed and
# automatic increments, each against a reference history, for the run-time-against-error
# figure (airbag.png, plot.sh).
#   NP=2 ranks; RUNS (default: all of the list below); REF_KEEP=1 reuses results/airbag-ref.csv
#   instead of running the reference again (~4 min).
# The reference: fixed 2.5e-5 s, NEWTON TOL 1e-9, every GMRES solve to 1e-10, printed every
# 1e-4 s. Every run prints the two sheet centres (nset CENTER) every 1e-3 s of time, as the
# study's deck does; the error of a run is the largest |u3 - u3_ref| over those 50 times and
# both centres, over the reference's largest |u3|.
# Runs: fixed-DT (the study's deck at increment DT), auto-TOL (gen airbag --auto 1 at ERROR TOL
# TOL: the scene's hourglass damping, HOURGLASS=1e5), plain-TOL (the same without it).
# Writes results/airbag.csv (one row per run: command, machine, date, commit and the figures;
# newton_all counts the iterations of rejected and cut-back attempts too, newton_per_inc is
# the accepted increments' own),
# results/airbag-ref.csv (the reference's centre history) and appends to results/run-info.txt.
# Wall times mean something only on an idle machine with NP <= cores.
set -u
cd "$(dirname "$0")"
RUNS=${RUNS:-fixed-1e-4 fixed-2e-4 auto-0.05 auto-0.02 auto-0.01 auto-0.005 plain-0.05}
. ./common.sh
scratch airbag
mkdir -p results
if [ -z "${REF_KEEP:-}" ] || [ ! -s results/airbag-ref.csv ]; then
  "$P" gen airbag --steps 2000 --dt 2.5e-5 --print 4 |
    sed 's/^\*STEP/*SOLVER, NEWTON TOL=1e-9, FORCING=FIXED, GMRES TOL=1e-10\n*STEP/' > "$W/ref.inp" || exit 1
  run ref "$W/ref.inp" --quiet
  [ "$(cat "$W/ref.rc")" = 0 ] || { echo "$0: the reference run failed ($W/ref.log)" >&2; exit 1; }
  cp "$W/ref/history-CENTER.csv" results/airbag-ref.csv
  echo "$now $commit airbag reference: gen airbag --steps 2000 --dt 2.5e-5 --print 4 + *SOLVER, NEWTON TOL=1e-9, FORCING=FIXED, GMRES TOL=1e-10; mpirun -np $NP; wall $(cat "$W/ref.wall") s on $host" >> results/run-info.txt
fi
# err HISTORY: the largest |u3 - u3_ref| at the reference's times, over the reference's largest |u3|
err() {
  awk -F, 'FNR == 1 { next }
           NR == FNR { k = sprintf("%.7f,%d", $1, $2); r[k] = $5; if ($5 > m) m = $5; if (-$5 > m) m = -$5; next }
           { k = sprintf("%.7f,%d", $1, $2); if (k in r) { d = $5 - r[k]; if (d < 0) d = -d; if (d > e) e = d; n++ } }
           END { printf "%.3e,%d", (m > 0 ? e / m : 0), n }' results/airbag-ref.csv "$1"
}
echo "command,machine,date,commit,run,rc,wall_s,increments,newton_all,newton_accepted,newton_per_inc,gmres,rejected,cutbacks,err_rel,rows_compared" > results/airbag.csv
for r in $RUNS; do
  kind=${r%%-*}; x=${r#*-}
  case $kind in
    fixed) args="--dt $x --steps $(awk -v x="$x" 'BEGIN { printf "%.0f", 0.05 / x }') --print $(awk -v x="$x" 'BEGIN { printf "%.0f", 1e-3 / x }')" ;;
    auto) args="--auto 1 --error-tol $x --print 10" ;;
    plain) args="--auto 1 --error-tol $x --print 10 --hourglass 0" ;;
    *) echo "$0: unknown run $r" >&2; exit 64 ;;
  esac
  # shellcheck disable=SC2086
  "$P" gen airbag $args > "$W/$r.inp" || exit 1
  run "$r" "$W/$r.inp" --quiet
  j="$W/$r.json"
  inc=$(count "$j" steps); nw=$(count "$j" newton_iterations); gm=$(count "$j" gmres_iterations)
  rj=$(count "$j" rejected_increments); cb=$(count "$j" cutbacks)
  acc=$(awk -F, 'NR > 1 && $8 == "accepted" { n++; k += $5 } END { printf "%d,%d", n, k }' "$W/$r/increments.csv")
  echo "gen airbag $args; mpirun -np $NP parasol run,$host,$now,$commit,$r,$(cat "$W/$r.rc"),$(cat "$W/$r.wall"),${acc%,*},$nw,${acc#*,},$(echo "scale=2; ${acc#*,} / ${acc%,*}" | bc),$gm,$rj,$cb,$(err "$W/$r/history-CENTER.csv")" >> results/airbag.csv
done
echo "$now $commit NP=$NP airbag.sh RUNS='$RUNS' on $host" >> results/run-info.txt
cat results/airbag.csv
