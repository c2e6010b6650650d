# pillow.awk: checks an airbag's history-CENTER.csv (t607, t900). Rows "time,node,u1,u2,u3",
# two per printed time (the two sheets' centre nodes; the top one has the larger node id).
#   -v L=side (m)   -v tend=last time (s, optional)   -v nmin=fewest printed times (optional)
# Fails (exit 1, one line on stdout) unless, at every printed time, the top centre has u3 > 0,
# the bottom one u3 < 0, mirror images to 1e-6 relative; the final top u3 is a pillow
# (0.2..0.3 L); from 10 ms on the top u3 stays within 1 % of its final value; and, when given,
# the last time is tend and there are at least nmin printed times. Also rejects a malformed
# header, non-numeric fields and a time with other than two rows.
function abs(x) { return x < 0 ? -x : x }
function flush() { if (cnt != 0 && cnt != 2) { printf "time %s: %d rows\n", t, cnt; bad = 1 }; return bad }
NR == 1 { if ($0 != "time,node,u1,u2,u3") { print "bad header " $0; bad = 1; exit }; next }
{ for (k = 1; k <= 5; k++) if ($k !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) { print "row " NR ": non-finite or malformed " $k; bad = 1; exit }
  if ($1 != t) { if (flush()) exit 1; t = $1; cnt = 0 }
  cnt++
  if (cnt == 1) { id1 = $2; z1 = $5; next }
  top = ($2 + 0 > id1 + 0) ? $5 : z1; bot = ($2 + 0 > id1 + 0) ? z1 : $5
  if (!(top > 0 && bot < 0) || abs(top + bot) > 1e-6 * abs(top)) {
    printf "t=%s: top u3 %.9g, bottom u3 %.9g: not a symmetric inflation\n", t, top, bot; bad = 1; exit }
  n++; tt[n] = t + 0; zz[n] = top }
END { if (bad) exit 1
      if (flush()) exit 1
      if (n < nmin + 0 || n == 0) { print "only " n " printed times"; exit 1 }
      if (tend != "" && abs(tt[n] - tend) > 1e-9) { print "last time " tt[n] ", want " tend; exit 1 }
      zf = zz[n]
      if (zf < 0.2 * L || zf > 0.3 * L) { printf "final top u3 %.6g m: not a pillow (0.2..0.3 L)\n", zf; exit 1 }
      for (i = 1; i <= n; i++)
        if (tt[i] >= 0.01 - 1e-9 && abs(zz[i] - zf) > 0.01 * zf) {
          printf "t=%.6g: top u3 %.6g m, final %.6g m: the pillow does not hold\n", tt[i], zz[i], zf; exit 1 } }
