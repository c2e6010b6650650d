#!/bin/sh
# experiments/opening/frames.sh: frames of the G12 opening as one PNG (frames.png): the canopy's
# element edges and the suspension lines at t = 0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5 and 6 s, read
# from the run's VTK frames with VTK's own XML readers (frames.py) and drawn by gnuplot.
#   NP=2 ranks; OUT=DIR draws an existing run's frames (a gen g12 run with frames every 0.05 s
#   or finer) instead of running gen g12 --output-frequency 50 (~3 min on 2 ranks).
# Writes frames.png, results/frames.txt (the frames drawn, with the date and commit) and the
# sidecar frames.png.sha256 (tests/t960; the frames themselves are not committed).
# Needs /usr/bin/python3 with VTK (Debian: python3-vtk9) and gnuplot.
set -u
cd "$(dirname "$0")"
root=$(cd ../.. && pwd)
. ../plotlib.sh
P=${PARASOL:-../../build/parasol}
NP=${NP:-2}
PY=/usr/bin/python3
"$PY" -c 'import vtk' 2>/dev/null || { echo "$0: needs VTK for $PY (apt-get install python3-vtk9)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
W=$(mktemp -d /tmp/frames.XXXXXX); trap 'rm -rf "$W"' EXIT
O=${OUT:-}
if [ -z "$O" ]; then
  "$P" gen g12 --output-frequency 50 > "$W/g12.inp" || exit 1
  O="$W/run"
  mpirun --oversubscribe -np "$NP" "$P" run "$W/g12.inp" --out "$O" --quiet || { echo "$0: the run failed" >&2; exit 1; }
fi
TIMES="0 0.05 0.1 0.15 0.2 0.3 0.5 6"
# shellcheck disable=SC2086
"$PY" frames.py "$O" "$W" $TIMES || exit 1
{
  term 1600 900
  echo "load '$STYLE'"; echo "set datafile separator whitespace"
  echo "set multiplot layout 2,4 title 'G12 opening (gen g12, no solver options): canopy element edges and suspension lines'"
  echo "set view 78, 20; set view equal xyz; unset xtics; unset ytics; unset ztics; unset border; unset key"
  echo "set xrange [-10:10]; set yrange [-10:10]; set zrange [0:21]"
  while read -r k t f; do
    echo "set title sprintf('t = %g s', $t)"
    echo "splot '$W/frame-$k.dat' with lines lw 0.4 lc rgb '#1f4e9c'"
  done < "$W/frames.txt"
  echo "unset multiplot"
} > "$W/frames.gp"
gnuplot "$W/frames.gp" > frames.png.tmp && mv frames.png.tmp frames.png || exit 1
mkdir -p results
{ echo "# frames.sh $(date -u +%Y-%m-%dT%H:%MZ), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown), NP=$NP, $(nproc) cores${OUT:+, frames of $OUT}: frame drawn, its time, its file"
  cat "$W/frames.txt"; } > results/frames.txt
sidecar frames.png results/frames.txt
echo "frames.png: $(tr '\n' ';' < "$W/frames.txt")"
