#!/bin/sh
# plot.sh: draws opening.png from the committed results of the full G12 opening (no run): the
# confluence reaction RF_z (the riser force: the opening-shock curve), the apex height (the vent
# seams' mean z above the held confluence) and the energies of OUT/energy.csv against time, with
# its sidecar opening.png.sha256 (tests/t960).
#   OUT=results folder (default results/ here)  PLOTS=PNG folder (default here)
set -eu
here=$(cd "$(dirname "$0")" && pwd); root=$(cd "$here/../.." && pwd)
. "$root/experiments/plotlib.sh"
OUT=${OUT:-$here/results}; PLOTS=${PLOTS:-$here}
rf=$OUT/full-g12-confluence.csv; apex=$OUT/full-g12-apex.csv; en=$OUT/full-g12-energy.csv
for f in "$rf" "$apex" "$en"; do [ -s "$f" ] || { echo "$0: $f missing" >&2; exit 1; }; done
gnuplot <<G
$(term 900 900)
load '$STYLE'
set output '$PLOTS/opening.png'
set datafile separator ','
set multiplot layout 3,1 title "G12 opening, gen g12 defaults, 2 ranks (results/full-g12-*.csv)"
set xlabel 't [s]'; set logscale x; set xrange [1e-3:6]
set ylabel 'confluence RF_z [N]'
plot '$rf' using 1:5 every ::1 with lines title 'riser force'
set ylabel 'apex height [m]'
plot '$apex' using 1:2 every ::1 with linespoints title 'vent seams, mean z'
set ylabel 'energy [J]'; set key left top
plot '$en' using 1:2 every ::1 with lines title 'kinetic', '' using 1:3 every ::1 with lines title 'internal', \
     '' using 1:4 every ::1 with lines title 'external work', '' using 1:5 every ::1 with lines title 'damping', \
     '' using 1:6 every ::1 with lines title 'balance'
unset multiplot
G
sidecar "$PLOTS/opening.png" "$rf" "$apex" "$en"
# airbag.png: run time against error of the study's airbag, fixed and automatic increments
# (results/airbag.csv, airbag.sh)
ab=$OUT/airbag.csv
[ -s "$ab" ] || { echo "$0: $ab missing" >&2; exit 1; }
awk -F, 'NR > 1 && $6 == 0 && $5 ~ /^fixed/ { print $15 "," $7 "," $5 }' "$ab" > "$PLOTS/airbag-fixed.tmp"
awk -F, 'NR > 1 && $6 == 0 && $5 ~ /^auto/ { print $15 "," $7 "," $5 }' "$ab" > "$PLOTS/airbag-auto.tmp"
awk -F, 'NR > 1 && $6 == 0 && $5 ~ /^plain/ { print $15 "," $7 "," $5 }' "$ab" > "$PLOTS/airbag-plain.tmp"
gnuplot <<G
$(term 800 560)
load '$STYLE'
set output '$PLOTS/airbag.png'
set title "study's airbag (gen airbag, n = 50, 0.05 s), 2 ranks, no solver options (results/airbag.csv)"
set logscale xy; set xlabel 'largest centre-deflection error / largest deflection (reference: fixed 2.5e-5 s)'
set ylabel 'wall [s]'; set key top right
plot '$PLOTS/airbag-fixed.tmp' using 1:2 with linespoints pt 7 title 'fixed increments (DIRECT)', \
     '' using 1:2:3 with labels offset 1,1 notitle, \
     '$PLOTS/airbag-auto.tmp' using 1:2 with linespoints pt 5 title 'automatic increments (ERROR TOL), HOURGLASS=1e5', \
     '' using 1:2:3 with labels offset 1,-1 notitle, \
     '$PLOTS/airbag-plain.tmp' using 1:2 with points pt 9 title 'automatic, no hourglass damping', \
     '' using 1:2:3 with labels offset 1,1 notitle
G
rm -f "$PLOTS/airbag-fixed.tmp" "$PLOTS/airbag-auto.tmp" "$PLOTS/airbag-plain.tmp"
sidecar "$PLOTS/airbag.png" "$ab"
