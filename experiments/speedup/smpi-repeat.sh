#!/bin/sh
# smpi-repeat.sh: how much of a simulated per-rank imbalance is the host's timing noise. Runs
# one scene, strategy and P under smpirun R times (the same binary, deck and partition: only
# the host's timing of the compute bursts differs), then reports for a phase (the element
# phase by default):
#   - each run's max/avg of the per-rank busy time (what smpi.sh's imb_mat column is);
#   - the per-rank ratio measured/predicted share: its spread within each run, and the
#     correlation of that ratio between runs (near 1: the ranks' excess is systematic, a cost
#     the balance model misses; near 0: it is noise, and a max over many ranks of it is a
#     bias that grows with P);
#   - the max/avg of the per-rank median and of the per-rank minimum over the R runs (host
#     noise only adds time, so the minimum is the estimate least inflated by it).
#   SCENE=g12 STRATEGY=weighted P=128 R=3 PLATFORM=cluster128 OUT=results/smpi-repeat
#   JOBS=1 (runs at once: 2 on this 2-core machine; each smpirun is one host process)
#   G12_ARGS / G12_START / AIRBAG_ARGS / AIRBAG_START / PRECOND / RUN_ARGS (more run options,
#   e.g. --weights F) as smpi.sh (the airbag from its 150th increment, each run resuming the start);
#   BURST_CLOCK=wall (common.sh's smpirun_b)
#   RESUME=1 keeps the runs whose JSON is in OUT (the report again from them)
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/speedup/common.sh"
SMPI_PARASOL=${SMPI_PARASOL:-$root/build-smpi/parasol}
[ -x "$SMPI_PARASOL" ] || { echo "$0: $SMPI_PARASOL not built (make smpi)" >&2; exit 1; }
SCENE=${SCENE:-g12}; STRATEGY=${STRATEGY:-weighted}; P=${P:-128}; R=${R:-3}; JOBS=${JOBS:-1}
RESUME=${RESUME:-0}
PLATFORM=${PLATFORM:-cluster128}; pf=$here/platforms/$PLATFORM.xml
AIRBAG_ARGS=${AIRBAG_ARGS:---n 50 --steps 200}; G12_ARGS=${G12_ARGS:---steps 10 --auto 0}
AIRBAG_START=${AIRBAG_START:-150}; G12_START=${G12_START:-0}
PRECOND=${PRECOND:-bjacobi}; RUN_ARGS=${RUN_ARGS:-}
OUT=${OUT:-$here/results/smpi-repeat}
mkdir -p "$OUT"; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export OMP_NUM_THREADS=1
smpi_hosts "$pf" > "$tmp/hosts"
scene_args "$SCENE" || exit 1
# shellcheck disable=SC2086
"$PARASOL" gen "$SCENE" $args > "$tmp/deck.inp"
# shellcheck disable=SC2086
[ "$start" -gt 0 ] && { start_prepare "$tmp/deck.inp" "$start" "$tmp/start" --precond "$PRECOND" $RUN_ARGS || exit 1; }
tag=$SCENE-$STRATEGY-$P
k=1
while [ "$k" -le "$R" ]; do
  j=0
  while [ "$j" -lt "$JOBS" ] && [ "$k" -le "$R" ]; do
    # shellcheck disable=SC2086
    ( [ "$RESUME" = 1 ] && [ -s "$OUT/$tag-r$k.json" ] && exit 0
      rs=""; [ "$start" -gt 0 ] && rs=$(start_copy "$tmp/start" "$start" "$tmp/o$k")
      t0=$(date +%s.%N)
      smpirun_b -np "$P" -platform "$pf" -hostfile "$tmp/hosts" \
        --log=xbt_cfg.thr:warning --log=smpi_config.thr:warning \
        "$SMPI_PARASOL" run "$tmp/deck.inp" --out "$tmp/o$k" --balance "$STRATEGY" --precond "$PRECOND" $RUN_ARGS $rs \
        --timing-json "$OUT/$tag-r$k.json" > "$OUT/$tag-r$k.txt" 2> "$tmp/err$k" || { tail -3 "$tmp/err$k" >&2; exit 1; }
      echo "$(date +%s.%N) $t0 $(load1)" | awk '{ printf "%.1f %s\n", $1 - $2, $3 }' > "$OUT/$tag-r$k.host" ) &
    j=$((j + 1)); k=$((k + 1))
  done
  wait
done
# per rank and run: matrices CPU, measured share, predicted share
for k in $(seq 1 "$R"); do
  jq -r --arg k "$k" '.per_rank[] | [$k, .rank, .matrices_cpu, .measured_share, .predicted_share] | @tsv' "$OUT/$tag-r$k.json"
done > "$tmp/ranks.tsv"
{ echo "# smpi-repeat.sh: $tag, R=$R runs (JOBS=$JOBS) on $PLATFORM; $(date -u '+%F %T') UTC, $(hostname), commit $(git -C "$root" describe --always --dirty 2>/dev/null)"
  echo "# deck: gen $SCENE $args (from increment $start); smpirun -np $P ... run --balance $STRATEGY --precond $PRECOND $RUN_ARGS (burst clock: $BURST_CLOCK)"
  for k in $(seq 1 "$R"); do echo "# run $k: host $(cat "$OUT/$tag-r$k.host") (s, load)"; done
  awk -F'\t' -v R="$R" '
    { k = $1; r = $2; m[k, r] = $3; q[k, r] = $4 / $5; n[k]++; if (r + 1 > nr) nr = r + 1 }
    END {
      for (k = 1; k <= R; k++) { s = 0; mx = 0; s1 = 0; s2 = 0
        for (r = 0; r < nr; r++) { s += m[k, r]; if (m[k, r] > mx) mx = m[k, r]; s1 += q[k, r]; s2 += q[k, r] * q[k, r] }
        mu = s1 / nr; printf "run %d: element phase max/avg %.4f; measured/predicted share: sd %.4f\n", k, mx / (s / nr), sqrt(s2 / nr - mu * mu) }
      for (a = 1; a <= R; a++) for (b = a + 1; b <= R; b++) { sa = sb = saa = sbb = sab = 0
        for (r = 0; r < nr; r++) { x = q[a, r]; y = q[b, r]; sa += x; sb += y; saa += x * x; sbb += y * y; sab += x * y }
        cv = sab / nr - sa * sb / nr / nr; va = saa / nr - sa * sa / nr / nr; vb = sbb / nr - sb * sb / nr / nr
        printf "runs %d and %d: correlation of the per-rank measured/predicted share %.3f\n", a, b, (va > 0 && vb > 0) ? cv / sqrt(va * vb) : 0 }
      s = 0; mx = 0
      for (r = 0; r < nr; r++) { c = 0; for (k = 1; k <= R; k++) v[++c] = m[k, r]
        for (i = 1; i <= c; i++) for (j = i + 1; j <= c; j++) if (v[j] < v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
        md = (c % 2) ? v[(c + 1) / 2] : (v[c / 2] + v[c / 2 + 1]) / 2; s += md; if (md > mx) mx = md }
      printf "per-rank median over the %d runs: element phase max/avg %.4f\n", R, mx / (s / nr)
      s = 0; mx = 0
      for (r = 0; r < nr; r++) { mn = m[1, r]; for (k = 2; k <= R; k++) if (m[k, r] < mn) mn = m[k, r]; s += mn; if (mn > mx) mx = mn }
      printf "per-rank minimum over the %d runs: element phase max/avg %.4f\n", R, mx / (s / nr) }' "$tmp/ranks.tsv"
} | tee "$OUT/$tag.txt"
