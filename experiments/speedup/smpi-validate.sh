#!/bin/sh
# smpi-validate.sh: SMPI's prediction against real runs on this machine, same decks and
# options, P = 1 and 2 (the rank counts this 2-core machine runs without oversubscription),
# with run.sh's latency-bandwidth formula model beside both.
#   real   mpirun -np P build/parasol run DECK --threads 1 OPTS   (Total: wall max over ranks,
#          and per-rank CPU with the MPI waits carved out: the compute a core did)
#   smpi   smpirun -np P on PLATFORM (default cluster128, whose nodes are this machine's cores),
#          the compute bursts on BURST_CLOCK (common.sh: wall by default, or cpu)
#          build-smpi/parasol run DECK OPTS                         (simulated wall and busy)
#   model  the real run's Total CPU max + (messages/P) L + (bytes/P)/B + allreduces 2 ceil(log2 P) L
#          with L = 1e-6 s, B = 12.5e9 B/s (cluster128's figures)
# Each pair is run REPEAT times (default 2) to show the host's noise. Writes
# results/smpi-validate.csv (one row per run) and results/smpi-validate.txt (the ratios).
#   SCENES="g12 airbag"  G12_ARGS="--steps 10 --auto 0"  G12_START=0
#   AIRBAG_ARGS="--n 50 --steps 200"  AIRBAG_START=150 (smpi.sh's window: every run resumes the
#   1-rank checkpoint of increment 150, common.sh's start_prepare)
#   OPTS="--precond bjacobi --balance weighted"  REPEAT=2  PLATFORM=cluster128  OUT=results
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/speedup/common.sh"
SMPI_PARASOL=${SMPI_PARASOL:-$root/build-smpi/parasol}
[ -x "$SMPI_PARASOL" ] || { echo "$0: $SMPI_PARASOL not built (make smpi)" >&2; exit 1; }
SCENES=${SCENES:-g12 airbag}; G12_ARGS=${G12_ARGS:---steps 10 --auto 0}; AIRBAG_ARGS=${AIRBAG_ARGS:---n 50 --steps 200}
G12_START=${G12_START:-0}; AIRBAG_START=${AIRBAG_START:-150}
OPTS=${OPTS:---precond bjacobi --balance weighted}; REPEAT=${REPEAT:-2}; PLATFORM=${PLATFORM:-cluster128}
OUT=${OUT:-$here/results}; LAT=1e-6; BW=12.5e9
pf=$here/platforms/$PLATFORM.xml
export OMP_NUM_THREADS=1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
smpi_hosts "$pf" > "$tmp/hosts"
csv=$OUT/smpi-validate.csv
echo "scene,ranks,kind,rep,wall_s,busy_max_s,busy_avg_s,wait_avg_s,newton,gmres_its,messages,bytes,allreduces,load1_before,load1_after,commit,date" > "$csv"
# row SCENE P KIND REP JSON LOAD_BEFORE
row() {
  jq -r --arg sc "$1" --arg p "$2" --arg k "$3" --arg r "$4" --arg l0 "$6" --arg l1 "$(load1)" '
    (.phases[] | select(.name == "Total")) as $t |
    [$sc, ($p | tonumber), $k, ($r | tonumber), $t.wall_max, $t.cpu_max, $t.cpu_avg,
     ([.per_rank[].wait_cpu] | add / length), .counts.newton_iterations, .counts.gmres_iterations,
     .counts.messages, .counts.bytes, ((.phases[] | select(.name == "Allreduce of dots and norms") | .calls) // 0),
     ($l0 | tonumber), ($l1 | tonumber), .commit, .date] | @csv' "$5" | tr -d '"' >> "$csv"
}
for scene in $SCENES; do
  scene_args "$scene" || exit 1
  # shellcheck disable=SC2086
  "$PARASOL" gen "$scene" $args > "$tmp/$scene.inp"
  # shellcheck disable=SC2086
  [ "$start" -gt 0 ] && { start_prepare "$tmp/$scene.inp" "$start" "$tmp/start-$scene" $OPTS || exit 1; }
  rep=1
  while [ "$rep" -le "$REPEAT" ]; do
    for P in 1 2; do
      rs=""; [ "$start" -gt 0 ] && rs=$(start_copy "$tmp/start-$scene" "$start" "$tmp/o")
      l0=$(load1)
      # shellcheck disable=SC2086
      mpirun --oversubscribe -np "$P" "$PARASOL" run "$tmp/$scene.inp" --out "$tmp/o" --quiet --threads 1 $OPTS $rs \
        --timing-json "$tmp/r.json" > "$tmp/log" 2>&1 || { echo "real $scene P=$P failed" >&2; tail -3 "$tmp/log" >&2; exit 1; }
      row "$scene" "$P" real "$rep" "$tmp/r.json" "$l0"
      rs=""; [ "$start" -gt 0 ] && rs=$(start_copy "$tmp/start-$scene" "$start" "$tmp/o")
      l0=$(load1)
      # shellcheck disable=SC2086
      smpirun_b -np "$P" -platform "$pf" -hostfile "$tmp/hosts" --log=xbt_cfg.thr:warning --log=smpi_config.thr:warning \
        "$SMPI_PARASOL" run "$tmp/$scene.inp" --out "$tmp/o" --quiet $OPTS $rs --timing-json "$tmp/s.json" > "$tmp/log" 2>&1 ||
        { echo "smpi $scene P=$P failed" >&2; tail -3 "$tmp/log" >&2; exit 1; }
      row "$scene" "$P" smpi "$rep" "$tmp/s.json" "$l0"
      echo "  $scene P=$P rep $rep: real wall $(jphase "$tmp/r.json" Total wall_max) s, smpi $(jphase "$tmp/s.json" Total wall_max) s (load $(load1))" >&2
    done
    rep=$((rep + 1))
  done
done
# the ratios, per scene and P: means over the repeats
awk -F, -v lat="$LAT" -v bw="$BW" 'NR == 1 { next }
  { k = $1 "," $2; keys[k] = 1; n[k, $3]++; w[k, $3] += $5; bm[k, $3] += $6; ba[k, $3] += $7
    if ($3 == "real") { msg[k] += $11; byt[k] += $12; ar[k] += $13 }
    ld[k] = ld[k] " " $14 "/" $15 }
  END {
    for (k in keys) {
      split(k, f, ","); P = f[2]; nr = n[k, "real"]; ns = n[k, "smpi"]
      rw = w[k, "real"] / nr; rc = bm[k, "real"] / nr; sw = w[k, "smpi"] / ns; sb = bm[k, "smpi"] / ns
      lg = 0; for (q = 1; q < P; q *= 2) lg++
      tc = P > 1 ? (msg[k] / nr / P) * lat + (byt[k] / nr / P) / bw + (ar[k] / nr) * 2 * lg * lat : 0
      printf "%-8s %2d %10.3f %10.3f %10.3f %10.3f %10.3f %10s %9.3f %9.3f %9.3f   load1 before/after:%s\n", f[1], P, rw, rc, sw, sb, rc + tc, "", sw / rw, sw / rc, sb / rc, ld[k] } }' "$csv" | sort > "$tmp/ratios"
{ printf "%-8s %2s %10s %10s %10s %10s %10s %10s %9s %9s %9s\n" scene P "real wall" "real cpu" "smpi wall" "smpi busy" model "" smpi/wall smpi/cpu busy/cpu
  cat "$tmp/ratios"; } > "$OUT/smpi-validate.txt"
{ echo; echo "real = mpirun on this machine (Total wall, max over ranks; cpu = Total CPU max over ranks, MPI waits carved out),"
  echo "smpi = smpirun on platforms/$PLATFORM.xml (simulated Total wall; busy = simulated Total with the waits carved out, max over ranks),"
  echo "model = real cpu + run.sh's latency-bandwidth term (L = $LAT s, B = $BW B/s); means over $REPEAT repeats; options: $OPTS"
  echo "decks: g12 = gen g12 $G12_ARGS (from increment $G12_START); airbag = gen airbag $AIRBAG_ARGS (from increment $AIRBAG_START)"
  echo "command: sh experiments/speedup/smpi-validate.sh (SCENES=\"$SCENES\" REPEAT=$REPEAT); $(date -u '+%F %T') UTC on $(hostname), $(getconf _NPROCESSORS_ONLN) cores"
  echo "commit: $(git -C "$root" describe --always --dirty 2>/dev/null || echo unknown)"; } >> "$OUT/smpi-validate.txt"
cat "$OUT/smpi-validate.txt" >&2
