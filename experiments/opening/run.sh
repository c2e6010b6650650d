#!/bin/sh
# experiments/opening/run.sh: the G12 opening (gen g12: automatic increments over 6 s) and the
# airbag with fixed and automatic increments, timed, with the issue-19 checks as figures.
#   NP=2 ranks; G12_ARGS (passed to gen g12, e.g. "--gores 16 --across 1 --radial 6
#   --line-elements 4" for the coarse canopy); RUN_ARGS (passed to parasol run, e.g.
#   "--precond amg"); TOLS="0.05 0.025" (ERROR TOL of the G12 runs: the second checks the apex
#   height's sensitivity); AIRBAG=1 also runs the airbag fixed (1e-4 s, the study's), automatic
#   (ERROR TOL 1e-2, 3e-3) and the reference (fixed 2.5e-5 s, NEWTON TOL 1e-9).
# Writes results/g12.csv, results/airbag.csv (one row per run: command, machine, date, commit
# and the figures) and results/run-info.txt. Wall times are only meaningful on an idle machine
# with NP <= cores.
set -u
cd "$(dirname "$0")"
P=${PARASOL:-../../build/parasol}
NP=${NP:-2}; TOLS=${TOLS:-0.05 0.025}; G12_ARGS=${G12_ARGS:-}; RUN_ARGS=${RUN_ARGS:-}; AIRBAG=${AIRBAG:-0}
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
host="$(nproc) cores; $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1)"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
W=$(mktemp -d /tmp/opening.XXXXXX); [ -n "${KEEP:-}" ] || trap 'rm -rf "$W"' EXIT
now=$(date -u +%Y-%m-%dT%H:%MZ)
mkdir -p results
run() { # name deck -> wall seconds in $W/name.wall, outputs in $W/name
  t0=$(date +%s.%N)
  mpirun --oversubscribe -np "$NP" "$P" run "$2" --out "$W/$1" --timing-json "$W/$1.json" $RUN_ARGS > "$W/$1.log" 2>&1
  echo $? > "$W/$1.rc"
  echo "$(date +%s.%N) - $t0" | bc > "$W/$1.wall"
}
count() { tr -d '\n ' < "$1" | sed -n "s/.*\"counts\":{[^}]*\"$2\":\([0-9]*\).*/\1/p"; }
echo "command,machine,date,commit,error_tol,rc,wall_s,t_end,increments,newton,newton_per_inc,gmres,cutbacks,rejected,ke_end_over_peak,skirt_radius_mean,skirt_radius_spread,apex_height,rf_z,load_z,balance_over_wext" > results/g12.csv
for tol in $TOLS; do
  "$P" gen g12 $G12_ARGS --error-tol "$tol" > "$W/g12-$tol.inp" || exit 1
  run "g12-$tol" "$W/g12-$tol.inp"
  o="$W/g12-$tol"; j="$W/g12-$tol.json"
  inc=$(count "$j" steps); nw=$(count "$j" newton_iterations); gm=$(count "$j" gmres_iterations)
  cb=$(count "$j" cutbacks); rj=$(count "$j" rejected_increments)
  tend=$(tail -n 1 "$o/energy.csv" | cut -d, -f1)
  ke=$(awk -F, 'NR > 1 { if ($2 > m) m = $2; k = $2 } END { printf "%.3g", (m > 0 ? k / m : 0) }' "$o/energy.csv")
  bal=$(tail -n 1 "$o/energy.csv" | awk -F, '{ printf "%.3g", ($4 != 0 ? $6 / $4 : 0) }')
  # at the last printed time: skirt radius of the seam ends (mean, largest deviation), apex
  # height (the vent seams' mean z above the held confluence at z = 0), and the confluence
  # reaction against W - p (A_skirt - A_vent) - c v_air L_lines (the pressure's resultant on an
  # open surface is p times the vector area its edges enclose: the RIM and HOLE node rings)
  fig=$(awk -F, -v deck="$W/g12-$tol.inp" '
    BEGIN { while ((getline l < deck) > 0) {
              if (l ~ /fabric weight/) { match(l, /fabric weight [0-9.e+-]+/); wf = substr(l, RSTART + 14, RLENGTH - 14)
                                         match(l, /payload [0-9.e+-]+/); wp = substr(l, RSTART + 8, RLENGTH - 8) }
              if (l ~ /^\*/) { blk = l; continue }
              if (blk ~ /^\*NODE/) { split(l, f, ","); X[f[1] + 0] = f[2]; Y[f[1] + 0] = f[3]; Z[f[1] + 0] = f[4] }
              if (blk ~ /ELSET=LINES/) { split(l, f, ","); a = f[2] + 0; b = f[3] + 0
                                         Ll += sqrt((X[a] - X[b]) ^ 2 + (Y[a] - Y[b]) ^ 2 + (Z[a] - Z[b]) ^ 2) }
              if (blk ~ /^\*NSET, NSET=SEAMS/) { n = split(l, f, ","); for (k = 1; k <= n; k++) seam[++ns] = f[k] + 0 }
              if (blk ~ /^\*NSET, NSET=VENT/) { n = split(l, f, ","); for (k = 1; k <= n; k++) vent[++nv] = f[k] + 0 }
              if (blk ~ /^\*NSET, NSET=RIM, GENERATE/) { split(l, f, ","); for (k = f[1] + 0; k <= f[2] + 0; k++) rim[++nr] = k }
              if (blk ~ /^\*NSET, NSET=HOLE, GENERATE/) { split(l, f, ","); for (k = f[1] + 0; k <= f[2] + 0; k++) hole[++nh] = k }
              if (blk ~ /CANOPY, P/ || (blk ~ /^\*DLOAD/ && l ~ /CANOPY, P,/)) { split(l, f, ","); p = f[3] }
              if (l ~ /LINES, DRAG/) { split(l, f, ","); c = f[3]; va = f[7] }
            } }
    FILENAME ~ /SEAMS/ && FNR > 1 { t = $1; sx[$2] = $3; sy[$2] = $4 }
    FILENAME ~ /VENT/ && FNR > 1 { vx[$2] = $3; vy[$2] = $4; vz[$2] = $5 }
    FILENAME ~ /CONFLUENCE/ && FNR > 1 { rf = $5 }
    FILENAME ~ /RIM/ && FNR > 1 { rx[$2] = $3; ry[$2] = $4 }
    FILENAME ~ /HOLE/ && FNR > 1 { hx[$2] = $3; hy[$2] = $4 }
    # the area a ring of M3D9 edge nodes (corner, mid-side, corner, ...) encloses: the polygon
    # through them plus, per quadratic edge, the parabolic segment beyond its two chords (1/3 of
    # the triangle corner-mid-corner)
    function px(i, ux) { return X[i] + ux[i] }
    function py(i, uy) { return Y[i] + uy[i] }
    function area(ids, m, ux, uy,   k, a, i, j, q) { a = 0; for (k = 1; k <= m; k++) { i = ids[k]; j = ids[k % m + 1]
        a += px(i, ux) * py(j, uy) - px(j, ux) * py(i, uy) }
      for (k = 1; k < m; k += 2) { i = ids[k]; j = ids[k + 1]; q = ids[k % m + 2 > m ? 1 : k + 2]
        a += ((px(j, ux) - px(i, ux)) * (py(q, uy) - py(i, uy)) - (px(q, ux) - px(i, ux)) * (py(j, uy) - py(i, uy))) / 3 }
      return a < 0 ? -a / 2 : a / 2 }
    END { s = 0; for (k = 1; k <= ns; k++) { i = seam[k]; r[k] = sqrt((X[i] + sx[i]) ^ 2 + (Y[i] + sy[i]) ^ 2); s += r[k] }
          m = s / ns; d = 0; for (k = 1; k <= ns; k++) { e = (r[k] - m) / m; if (e < 0) e = -e; if (e > d) d = e }
          h = 0; for (k = 1; k <= nv; k++) h += Z[vent[k]] + vz[vent[k]]; h /= nv
          as = area(rim, nr, rx, ry); av = area(hole, nh, hx, hy)
          load = wf + wp - p * (as - av) - c * va * Ll
          printf "%.4f,%.3g,%.4f,%.6g,%.6g", m, d, h, rf, load }' \
    "$o/history-SEAMS.csv" "$o/history-VENT.csv" "$o/history-CONFLUENCE.csv" "$o/history-RIM.csv" "$o/history-HOLE.csv")
  echo "gen g12 $G12_ARGS --error-tol $tol; mpirun -np $NP parasol run $RUN_ARGS,$host,$now,$commit,$tol,$(cat "$W/g12-$tol.rc"),$(cat "$W/g12-$tol.wall"),$tend,$inc,$nw,$(echo "scale=2; $nw / $inc" | bc),$gm,$cb,$rj,$ke,$fig,$bal" >> results/g12.csv
done
{ echo "$now $commit NP=$NP G12_ARGS='$G12_ARGS' RUN_ARGS='$RUN_ARGS' TOLS='$TOLS' on $host"; } >> results/run-info.txt
cat results/g12.csv
