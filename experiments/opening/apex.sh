#!/bin/sh
# experiments/opening/apex.sh DECK VENT_HISTORY: the apex height of a gen g12 run against time
# (time,apex_height: the mean current z of the VENT nodes, the confluence held at z = 0), from
# the deck's node coordinates and OUT/history-VENT.csv. run.sh writes results/full-g12-apex.csv
# with it.
awk -F, 'NR == FNR { if ($0 ~ /^\*/) { blk = $0; next }
                     if (blk ~ /^\*NODE/) Z[$1 + 0] = $4; next }
         FNR == 1 { print "time,apex_height"; next }
         { if ($1 != t && n > 0) { printf "%s,%.6f\n", t, s / n; s = 0; n = 0 } t = $1; s += Z[$2 + 0] + $5; n++ }
         END { if (n > 0) printf "%s,%.6f\n", t, s / n }' "$1" "$2"
