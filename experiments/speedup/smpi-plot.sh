#!/bin/sh
# smpi-plot.sh: the plots of an smpi.sh sweep, from OUT/speedup.csv and OUT/run-info.txt only
# (no run), each with its sidecar PNG.sha256 (tests/t960):
#   OUT/smpi-SCENE-speedup.png   speed-up of Total, "Matrices generation and assemblage" and
#                                "GMRES solver" against P, one line per strategy (the study's
#                                Figs. 8 and 11 are these three curves for one strategy)
#   OUT/smpi-SCENE-balance.png   the simulated imbalance max/avg of the element phase and of
#                                the whole step (per-rank Total, waits carved out), and the
#                                share of MPI waits in the step, against P
#   OUT=results/smpi-cluster128   SCENES="airbag g12"
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/plotlib.sh"
OUT=${OUT:-$here/results/smpi-cluster128}; SCENES=${SCENES:-airbag g12}
csv=$OUT/speedup.csv; info=$OUT/run-info.txt
[ -s "$csv" ] && [ -s "$info" ] || { echo "$0: no $csv or $info (run smpi.sh)" >&2; exit 1; }
pname=$(sed -n 's/^platform=\([^ ]*\).*/\1/p' "$info")
for scene in $SCENES; do
  grep -q "^$pname,$scene," "$csv" || continue
  # run-info.txt's "partial: not run: SCENE STRATEGY P = ...; SCENE ..." names this scene?
  partial=""; grep '^partial' "$info" | grep -q "[:;] $scene " && partial="\\nPARTIAL SWEEP: strategies or P missing (run-info.txt)"
  args=$(sed -n "s/.*$scene=\([^;]*\).*/\1/p" "$info" | head -1)
  strats=""
  for s in $STRATEGIES $(cut -d, -f3 "$csv" | sort -u); do   # plotlib's order first, then any other
    case " $strats " in *" $s "*) continue ;; esac
    grep -q "^$pname,$scene,$s," "$csv" && strats="$strats $s"
  done
  # one gnuplot 'plot' clause per strategy: COL = the CSV column, DT = dash type
  series() {
    _c=$1; _sep=""
    for s in $strats; do
      lc=$(scol "$s"); pt=$(spt "$s")
      case $s in block|metis|weighted|weighted-fit|multi|calibrated|rcb|sfc) ;; *) lc="'#000000'"; pt=1 ;; esac
      printf "%s'%s' skip 1 using (strcol(2) eq '%s' && strcol(3) eq '%s' ? \$4 : NaN):%s with linespoints lc rgb %s pt %s title '%s'" \
        "$_sep" "$csv" "$scene" "$s" "$_c" "$lc" "$pt" "$s"
      _sep=", "
    done
  }
  png=$OUT/smpi-$scene-speedup.png
  gnuplot <<G
$(term 1500 560)
load '$STYLE'
set output '$png'
set multiplot layout 1,3 title "$scene (gen $scene $args) on the simulated $pname (SimGrid SMPI): speed-up T(1)/T(P) of simulated wall time, per strategy$partial"
set logscale xy 2; set format x '%g'; set format y '%g'; set xtics 2; set grid
set xrange [1:128]; set yrange [0.25:256]; set key top left font ',9'
set xlabel 'ranks P'; set ylabel 'speed-up'
set title 'Total'
plot x title 'ideal' with lines dt 2 lc rgb c_ideal, $(series 5)
set title 'Matrices generation and assemblage'
plot x title 'ideal' with lines dt 2 lc rgb c_ideal, $(series 6)
set title 'GMRES solver'
plot x title 'ideal' with lines dt 2 lc rgb c_ideal, $(series 7)
unset multiplot
G
  sidecar "$png" "$csv" "$info"
  png=$OUT/smpi-$scene-balance.png
  gnuplot <<G
$(term 1500 560)
load '$STYLE'
set output '$png'
set multiplot layout 1,3 title "$scene on the simulated $pname: balance and waits (simulated seconds; busy = the rank's time with its MPI waits carved out)$partial"
set logscale x 2; set format x '%g'; set xtics 2; set grid; set xrange [1:128]; set key top left font ',9'
set xlabel 'ranks P'
set title 'element phase: busy max/avg over ranks'; set ylabel 'imbalance'; set yrange [0.95:*]
plot 1.05 title '1.05' with lines dt 3 lc rgb c_ideal, $(series 9)
set title 'whole step: per-rank Total busy, max/avg'
plot 1.05 title '1.05' with lines dt 3 lc rgb c_ideal, $(series 11)
set title 'MPI waits: share of the step (avg over ranks)'; set ylabel 'share'; set yrange [0:1]
plot $(series 12)
unset multiplot
G
  sidecar "$png" "$csv" "$info"
done
