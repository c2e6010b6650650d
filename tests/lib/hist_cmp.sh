# hist_cmp.sh: what the shell tests share, sourced by them: comparison of two node-history
# CSVs, and counts read from a timing JSON.
# json_count FILE KEY: the integer value of "KEY" in a --timing-json file (empty if absent)
json_count() { sed -n "s/.*\"$2\": *\([0-9]*\).*/\1/p" "$1"; }
# cmp_hist A B TOL: same rows, max |u_A - u_B| <= TOL * max |u_A|
cmp_hist() {
  awk -F, -v tol="$3" '
    FNR == 1 { next }
    NR == FNR { t[FNR] = $1; n[FNR] = $2; u1[FNR] = $3; u2[FNR] = $4; u3[FNR] = $5; na = FNR
                for (k = 3; k <= 5; k++) { a = $k < 0 ? -$k : $k; if (a > m) m = a }; next }
    { nb = FNR
      if (!(FNR in n) || n[FNR] != $2 || t[FNR] != $1) { printf "row %d: (%s, %s) vs (%s, %s)\n", FNR, t[FNR], n[FNR], $1, $2; bad = 1; exit }
      d = u1[FNR] - $3; if (d < 0) d = -d; if (d > dm) dm = d
      d = u2[FNR] - $4; if (d < 0) d = -d; if (d > dm) dm = d
      d = u3[FNR] - $5; if (d < 0) d = -d; if (d > dm) dm = d }
    END { if (bad) exit 1
          if (na != nb) { printf "%d rows vs %d\n", na, nb; exit 1 }
          if (na < 3) { printf "only %d rows\n", na; exit 1 }
          if (!(m > 0)) { print "history never moves"; exit 1 }
          if (dm > tol * m) { printf "max |du| %.3e = %.3e of max |u| %.3e\n", dm, dm / m, m; exit 1 } }' "$1" "$2"
}
