#!/bin/sh
# smpi.sh: the speed-up study on a simulated cluster. parasol's SMPI build (make smpi) runs
# under SimGrid's smpirun on a platform of platforms/: every rank's compute is timed on this
# machine (on the wall clock: BURST_CLOCK below) and charged to its simulated host, every message and collective
# goes through SimGrid's network model, and the timing report is in simulated seconds.
# For each scene, strategy and P it keeps the run's Table-2 report and timing JSON
# (OUT/runs/SCENE-STRATEGY-P.{txt,json}) and appends a row to OUT/smpi.csv (so a sweep cut
# short leaves every finished run); at the end OUT/speedup.csv (speed-ups against the mean of
# the scene's P = 1 runs) and the plots (smpi-plot.sh).
#   PLATFORM=cluster128 (platforms/NAME.xml, or a path)   RANKS="1 2 4 8 16 32 64 128"
#   SCENES="airbag g12" (empty: no runs, only the CSV, speed-ups and plots again from OUT/runs)   STRATEGIES="block metis weighted multi calibrated" (any --balance name)
#   AIRBAG_ARGS="--n 50 --steps 200" AIRBAG_START=150 (the window timed: from the 150th accepted
#   increment, t = 0.0146 s, to 0.02 s, 54 increments whose GMRES per Newton is the whole
#   500-increment run's; common.sh's start_prepare; experiments/speedup/README.md)
#   G12_ARGS="--steps 10 --auto 0" G12_START=0 (the study's 10 steps from the unstressed state)
#   PRECOND=bjacobi (explicit: the SMPI build has no AMG to fall back to)   RUN_ARGS="" (more run options)
#   OUT=results/smpi-PLATFORM   WEIGHTS=OUT/weights.txt (parasol calibrate writes it when missing)
#   CALIBRATE_SECONDS=2   RESUME=1 (skip runs whose JSON is there)   PLOT=1
#   BURST_CLOCK=wall (burstclock.c: SimGrid's bursts on the wall clock) or cpu (SimGrid's thread CPU clock)
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/speedup/common.sh"   # PARASOL (gen, calibrate), jq, jphase, jcount, load1
SMPI_PARASOL=${SMPI_PARASOL:-$root/build-smpi/parasol}
[ -x "$SMPI_PARASOL" ] || { echo "$0: $SMPI_PARASOL not built (make smpi; needs libsimgrid-dev)" >&2; exit 1; }
command -v smpirun >/dev/null 2>&1 || { echo "$0: smpirun not found (apt-get install libsimgrid-dev)" >&2; exit 1; }
PLATFORM=${PLATFORM:-cluster128}
case $PLATFORM in */*) pf=$PLATFORM; pname=$(basename "$PLATFORM" .xml) ;; *) pf=$here/platforms/$PLATFORM.xml; pname=$PLATFORM ;; esac
[ -f "$pf" ] || { echo "$0: no platform $pf" >&2; exit 1; }
SCENES=${SCENES-airbag g12}; RANKS=${RANKS:-1 2 4 8 16 32 64 128}
STRATEGIES=${STRATEGIES:-block metis weighted multi calibrated}
AIRBAG_ARGS=${AIRBAG_ARGS:---n 50 --steps 200}; G12_ARGS=${G12_ARGS:---steps 10 --auto 0}
AIRBAG_START=${AIRBAG_START:-150}; G12_START=${G12_START:-0}
PRECOND=${PRECOND:-bjacobi}; RUN_ARGS=${RUN_ARGS:-}
STRATEGIES_ORDER="block metis weighted weighted-fit multi calibrated rcb sfc"   # experiments/plotlib.sh's
OUT=${OUT:-$here/results/smpi-$pname}; WEIGHTS=${WEIGHTS:-$OUT/weights.txt}
CALIBRATE_SECONDS=${CALIBRATE_SECONDS:-2}; RESUME=${RESUME:-0}; PLOT=${PLOT:-1}
export OMP_NUM_THREADS=1
mkdir -p "$OUT/runs"; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

smpi_hosts "$pf" > "$tmp/hosts"
nhost=$(wc -l < "$tmp/hosts")
[ "$nhost" -gt 0 ] || { echo "$0: $pf: no <cluster prefix= radical=0-N suffix=>" >&2; exit 1; }

case " $STRATEGIES " in *" calibrated "*)
  if [ ! -s "$WEIGHTS" ] && [ -n "$SCENES" ]; then
    echo "smpi.sh: parasol calibrate --seconds $CALIBRATE_SECONDS --out $WEIGHTS" >&2
    "$PARASOL" calibrate --seconds "$CALIBRATE_SECONDS" --out "$WEIGHTS" > "$OUT/calibrate.txt"
  fi ;;
esac

csv=$OUT/smpi.csv
hdr="platform,scene,strategy,ranks,increments,newton,gmres_its,total_wall_s,total_busy_max_s,total_busy_avg_s,mat_wall_s,mat_busy_max_s,mat_busy_avg_s,gmres_wall_s,gmres_busy_max_s,gmres_busy_avg_s,wait_avg_s,halo_wall_avg_s,reduce_wall_avg_s,imb_mat,imb_gmres,imb_total_busy,wait_share,rows_share,host_s,load1,commit,date"
[ -s "$csv" ] && [ "$RESUME" = 1 ] || echo "$hdr" > "$csv"
# row SCENE STRATEGY P JSON HOST_S: one CSV row from a run's timing JSON (simulated seconds;
# busy = the phase's time with the MPI waits carved out; wall = max over ranks)
row() {
  jq -r --arg pf "$pname" --arg sc "$1" --arg st "$2" --arg hs "$5" --arg ld "${6:-$(load1)}" '
    def ph(n): .phases[] | select(.name == n);
    (ph("Total")) as $t | (ph("Matrices generation and assemblage")) as $m | (ph("GMRES solver")) as $g |
    ([.per_rank[].wait_cpu] | add / length) as $w |
    ([.phases[] | select(.parent == null and .name != "Total") | .wall_avg] | add) as $rows |
    [$pf, $sc, $st, .ranks, (.counts.steps // .steps), .counts.newton_iterations, .counts.gmres_iterations,
     $t.wall_max, $t.cpu_max, $t.cpu_avg, $m.wall_max, $m.cpu_max, $m.cpu_avg,
     $g.wall_max, $g.cpu_max, $g.cpu_avg, $w,
     ((ph("halo exchange") | .wall_avg) // 0), ((ph("Allreduce of dots and norms") | .wall_avg) // 0),
     (if $m.cpu_avg > 0 then $m.cpu_max / $m.cpu_avg else 1 end),
     (if $g.cpu_avg > 0 then $g.cpu_max / $g.cpu_avg else 1 end),
     (if $t.cpu_avg > 0 then $t.cpu_max / $t.cpu_avg else 1 end),
     (if $t.wall_avg > 0 then $w / $t.wall_avg else 0 end),
     (if $t.wall_avg > 0 then $rows / $t.wall_avg else 0 end),
     ($hs | tonumber), ($ld | tonumber), .commit, .date] | @csv' "$4" | tr -d '"'
}

for scene in $SCENES; do
  scene_args "$scene" || exit 1
  # shellcheck disable=SC2086
  "$PARASOL" gen "$scene" $args > "$tmp/$scene.inp"
  # replaced only when it changes, and by a rename: another sweep into OUT may be reading it
  cmp -s "$tmp/$scene.inp" "$OUT/$scene.inp" || { cp "$tmp/$scene.inp" "$OUT/.$scene.inp.$$" && mv "$OUT/.$scene.inp.$$" "$OUT/$scene.inp"; }
  # shellcheck disable=SC2086
  [ "$start" -gt 0 ] && { start_prepare "$OUT/$scene.inp" "$start" "$OUT/start-$scene" --precond "$PRECOND" $RUN_ARGS || exit 1; }
  for strat in $STRATEGIES; do
    wa=""; [ "$strat" = calibrated ] && wa="--weights $WEIGHTS"
    for P in $RANKS; do
      [ "$P" -le "$nhost" ] || { echo "smpi.sh: $pname has $nhost hosts, P=$P skipped" >&2; continue; }
      base=$OUT/runs/$scene-$strat-$P
      [ "$RESUME" = 1 ] && [ -s "$base.json" ] && continue
      rs=""; [ "$start" -gt 0 ] && rs=$(start_copy "$OUT/start-$scene" "$start" "$tmp/o")
      t0=$(date +%s.%N)
      # shellcheck disable=SC2086
      if ! smpirun_b -np "$P" -platform "$pf" -hostfile "$tmp/hosts" --log=xbt_cfg.thr:warning --log=smpi_config.thr:warning \
           "$SMPI_PARASOL" run "$OUT/$scene.inp" --out "$tmp/o" --balance "$strat" --precond "$PRECOND" $wa $RUN_ARGS $rs \
           --timing-json "$base.json" > "$base.txt" 2> "$tmp/err"; then
        echo "smpi.sh: $scene $strat P=$P failed:" >&2; tail -5 "$tmp/err" >&2; rm -f "$base.json"; continue
      fi
      hs=$(echo "$(date +%s.%N) $t0" | awk '{ printf "%.1f", $1 - $2 }')
      echo "$hs $(load1)" > "$base.host"
      row "$scene" "$strat" "$P" "$base.json" "$hs" >> "$csv"
      echo "  $pname $scene $strat P=$P: simulated $(jphase "$base.json" Total wall_max) s, host $hs s (load $(load1))" >&2
    done
  done
done

# the CSV again from every run in OUT/runs (this sweep's and earlier or concurrent ones'),
# in the order scene, strategy (plotlib's order, then others), P
for j in "$OUT"/runs/*.json; do
  [ -s "$j" ] || continue
  b=$(basename "$j" .json); sc=${b%%-*}; P=${b##*-}; st=${b#"$sc"-}; st=${st%-"$P"}
  o=99; i=0; for s in $STRATEGIES_ORDER; do [ "$s" = "$st" ] && o=$i; i=$((i + 1)); done
  hl=$(cat "${j%.json}.host" 2>/dev/null || echo "0 0")
  printf '%s %02d %04d ' "$sc" "$o" "$P"; row "$sc" "$st" "$P" "$j" "${hl% *}" "${hl#* }"
done | sort | cut -d' ' -f4- > "$tmp/rows"
{ echo "$hdr"; cat "$tmp/rows"; } > "$csv"

# speed-ups against the mean of the scene's P = 1 runs (wall = simulated elapsed, max over
# ranks): at P = 1 every strategy runs the same computation, so their spread is the host's
# noise in timing it, and the mean is the better reference
awk -F, -v OFS=, 'NR == 1 { next }
  { line[NR] = $0; if ($4 == 1) { n1[$2]++; t1[$2] += $8; m1[$2] += $11; g1[$2] += $14 } }
  END { print "platform,scene,strategy,ranks,speedup_total,speedup_mat,speedup_gmres,efficiency_total,imb_mat,imb_gmres,imb_total_busy,wait_share,t1_total_s,t1_runs"
        for (i = 2; i <= NR; i++) { split(line[i], f, ","); k = f[2]; if (!(k in n1)) continue
          T = t1[k] / n1[k]; M = m1[k] / n1[k]; G = g1[k] / n1[k]
          printf "%s,%s,%s,%d,%.4f,%.4f,%.4f,%.4f,%s,%s,%s,%s,%.4f,%d\n", f[1], f[2], f[3], f[4], T / f[8], M / f[11], G / f[14],
            T / f[8] / f[4], f[20], f[21], f[22], f[23], T, n1[k] } }' "$csv" > "$OUT/speedup.csv"
# the last sweep's settings (lines up to "runs:") stay when this invocation ran nothing
# (SCENES empty: CSV and plots again), so a redraw does not overwrite what the runs were
{ if [ -z "$SCENES" ] && [ -s "$OUT/run-info.txt" ]; then sed -n '/^runs: /q; p' "$OUT/run-info.txt"
  else
  echo "platform=$pname ($pf)"; echo "scenes=$SCENES; airbag=$AIRBAG_ARGS (from increment $AIRBAG_START); g12=$G12_ARGS (from increment $G12_START); precond=$PRECOND; run_args=$RUN_ARGS"
  echo "strategies=$STRATEGIES; ranks=$RANKS"; echo "smpirun: $(smpirun -version 2>&1 | head -1); compute bursts timed on the $BURST_CLOCK clock (BURST_CLOCK)"
  echo "tree: $(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown) (build/ and build-smpi/ built from it; each row names its binary's commit)"
  echo "finished $(date -u '+%F %T') UTC on $(hostname), $(getconf _NPROCESSORS_ONLN) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
  fi
  # what OUT/runs holds, per scene and strategy; "partial:" names what the full sweep
  # (P = 1, 2, 4, ..., 128 for the five strategies of the study and both scenes) lacks
  awk -F, 'NR > 1 { k = $2 " " $3; if (!(k in r)) { o[++n] = k; r[k] = "" }; r[k] = r[k] " " $4; h[$2 SUBSEP $3 SUBSEP $4] = 1 }
    END { for (i = 1; i <= n; i++) printf "runs: %s P =%s\n", o[i], r[o[i]]
          ns = split("airbag g12", S, " "); nt = split("block metis weighted multi calibrated", T, " ")
          for (a = 1; a <= ns; a++) for (b = 1; b <= nt; b++) { m = ""; for (p = 1; p <= 128; p *= 2) if (!((S[a] SUBSEP T[b] SUBSEP p) in h)) m = m " " p
            if (m != "") miss = miss sprintf("%s%s %s P =%s", miss == "" ? "" : "; ", S[a], T[b], m) }
          if (miss != "") print "partial: not run: " miss }' "$csv"; } > "$tmp/run-info.txt"
mv "$tmp/run-info.txt" "$OUT/run-info.txt"
[ "$PLOT" = 1 ] && command -v gnuplot >/dev/null 2>&1 || exit 0
OUT=$OUT sh "$here/smpi-plot.sh"
