#!/bin/sh
# experiments/opening/run.sh: the G12 opening (gen g12: automatic increments over 6 s), timed,
# with the issue-19 checks as figures (the airbag's fixed and automatic runs: airbag.sh).
#   NP=2 ranks; G12_ARGS (passed to gen g12, e.g. "--gores 16 --across 1 --radial 6
#   --line-elements 4" for the coarse canopy); RUN_ARGS (passed to parasol run, e.g.
#   "--precond amg"); TOLS="0.05 0.025" (ERROR TOL of the G12 runs: the second checks the apex
#   height's sensitivity); CSV (default results/g12.csv); KEEP=1 keeps the run directories;
#   SAVE=PREFIX keeps the first tolerance's histories for plot.sh as PREFIX-{confluence,apex,
#   energy,increments}.csv (the full G12's: SAVE=results/full-g12 CSV=results/full-g12.csv).
# Writes CSV (one row per run: command, machine, date, commit and the figures) and appends to
# results/run-info.txt. Wall times are only meaningful on an idle machine with NP <= cores.
set -u
cd "$(dirname "$0")"
NP=${NP:-2}; TOLS=${TOLS:-0.05 0.025}; G12_ARGS=${G12_ARGS:-}; RUN_ARGS=${RUN_ARGS:-}; CSV=${CSV:-results/g12.csv}; SAVE=${SAVE:-}
. ./common.sh
scratch opening
mkdir -p results
echo "command,machine,date,commit,error_tol,rc,wall_s,t_end,increments,newton,newton_per_inc,newton_accepted_per_inc,gmres,cutbacks,rejected,ke_end_over_peak,skirt_radius_mean,skirt_radius_spread,apex_height,rf_z,load_z,balance_over_wext" > "$CSV"
for tol in $TOLS; do
  "$P" gen g12 $G12_ARGS --error-tol "$tol" > "$W/g12-$tol.inp" || exit 1
  # shellcheck disable=SC2086
  run "g12-$tol" "$W/g12-$tol.inp" $RUN_ARGS
  o="$W/g12-$tol"; j="$W/g12-$tol.json"
  inc=$(count "$j" steps); nw=$(count "$j" newton_iterations); gm=$(count "$j" gmres_iterations)
  cb=$(count "$j" cutbacks); rj=$(count "$j" rejected_increments)
  tend=$(tail -n 1 "$o/energy.csv" | cut -d, -f1)
  ke=$(awk -F, 'NR > 1 { if ($2 > m) m = $2; k = $2 } END { printf "%.3g", (m > 0 ? k / m : 0) }' "$o/energy.csv")
  bal=$(tail -n 1 "$o/energy.csv" | awk -F, '{ printf "%.3g", ($4 != 0 ? $6 / $4 : 0) }')
  fig=$(sh figures.sh "$W/g12-$tol.inp" "$o")
  nacc=$(awk -F, 'NR > 1 && $8 == "accepted" { n++; k += $5 } END { printf "%.2f", k / n }' "$o/increments.csv")
  if [ -n "$SAVE" ]; then
    cp "$o/history-CONFLUENCE.csv" "$SAVE-confluence.csv"; cp "$o/energy.csv" "$SAVE-energy.csv"
    cp "$o/increments.csv" "$SAVE-increments.csv"; sh apex.sh "$W/g12-$tol.inp" "$o/history-VENT.csv" > "$SAVE-apex.csv"
    SAVE=
  fi
  echo "gen g12 $G12_ARGS --error-tol $tol; mpirun -np $NP parasol run $RUN_ARGS,$host,$now,$commit,$tol,$(cat "$W/g12-$tol.rc"),$(cat "$W/g12-$tol.wall"),$tend,$inc,$nw,$(echo "scale=2; $nw / $inc" | bc),$nacc,$gm,$cb,$rj,$ke,$fig,$bal" >> "$CSV"
done
{ echo "$now $commit NP=$NP G12_ARGS='$G12_ARGS' RUN_ARGS='$RUN_ARGS' TOLS='$TOLS' on $host"; } >> results/run-info.txt
cat "$CSV"
