# t511_gmsh_second_order: gmsh 4.8's second-order incomplete meshes read as they are
# (tests/fixtures/gmsh: square2.geo, and the square2-tri6.inp (CPS6) and square2-quad8.inp
# (CPS8) that `gmsh -2 -format inp` made of it), under a plane patch test: every boundary node
# of the 1 m x 0.8 m rectangle moved by the uniform deformation F = [[1.04, 0.02], [0.01, 1.03]],
# every node held at z = 0, the interior nodes free, two *STATIC increments. Asserts: the model
# has as many nodes and M3D6 (M3D8) elements as the file's blocks; one warning names TYPE=CPS6
# (CPS8) at its line; every node ends on the linear field (F - I) X to 1e-9 of the largest
# displacement, which holds only if the mid-side nodes are where M3D6/M3D8 expect them. Where
# gmsh 4.8 is installed, square2.geo still makes both files.
. tests/lib/common.sh
F=tests/fixtures/gmsh
check() { # file, gmsh type, parasol type
  inp=$F/$1
  awk -v inc="$PWD/$inp" 'BEGIN { print "*INCLUDE, INPUT=" inc }
    toupper($0) ~ /^\*NODE$/ { on = 1; next } /^\*/ { on = 0 }
    on && NF { sub(/,$/, ""); split($0, f, ","); n++; id[n] = f[1] + 0; x[n] = f[2] + 0; y[n] = f[3] + 0 }
    END {
      print "*MATERIAL, NAME=FILM\n*ELASTIC\n1e6, 0.3\n*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=FILM\n0.001\n*BOUNDARY"
      for (k = 1; k <= n; k++) {
        printf "%d, 3, 3, 0\n", id[k]
        if (x[k] < 1e-12 || x[k] > 1 - 1e-12 || y[k] < 1e-12 || y[k] > 0.8 - 1e-12)
          printf "%d, 1, 1, %.17g\n%d, 2, 2, %.17g\n", id[k], 0.04 * x[k] + 0.02 * y[k], id[k], 0.01 * x[k] + 0.03 * y[k]
      }
      print "*SOLVER, NEWTON TOL=1e-12, GMRES TOL=1e-14\n*STEP\n*STATIC\n0.5, 1\n*NODE PRINT, NSET=SKIN, FREQUENCY=1\nU\n*END STEP"
    }' "$inp" > "$T/$1"
  "$PARASOL" run "$T/$1" --out "$T/o-$1" --threads 1 > "$T/out" 2> "$T/err" || fail "$1: run: $(cat "$T/err")"
  count() { awk -v kw="$1" 'toupper($0) ~ /^\*/ { on = (toupper($0) ~ kw) ; next } on && NF { n++ } END { print n + 0 }' "$inp"; }
  nn=$(count '^\*NODE$'); ne=$(count "TYPE=$2")
  [ "$ne" -gt 10 ] || fail "$1: only $ne $2 elements"
  grep -q "model: $nn nodes, $ne elements (.*$3 $ne," "$T/out" || fail "$1: model line $(grep 'model:' "$T/out"), the file has $nn nodes, $ne $2"
  line=$(grep -n -i "^\*ELEMENT, *type=$2" "$inp" | cut -d: -f1)
  [ "$(grep -c 'warning:' "$T/err")" = 1 ] || fail "$1: want one warning: $(cat "$T/err")"
  grep -q "^parasol: warning: .*$1:$line: TYPE=$2 (.*) is read as $3, a membrane" "$T/err" ||
    fail "$1: warning: $(cat "$T/err")"
  # the last printed time: every node on the linear field
  awk -F, -v file="$1" -v nodes="$nn" '
    FILENAME == ARGV[1] { if (toupper($0) ~ /^\*NODE$/) { on = 1; next } if ($0 ~ /^\*/) { on = 0 }
                          if (on && NF) { sub(/,$/, ""); x[$1 + 0] = $2 + 0; y[$1 + 0] = $3 + 0 } next }
    FNR == 1 { next }
    { t = $1 + 0; if (t > tl) { tl = t; delete u1; delete u2; delete u3; n = 0 }
      if (t == tl) { k = $2 + 0; u1[k] = $3; u2[k] = $4; u3[k] = $5; n++ } }
    END {
      if (tl != 1 || n != nodes) { printf "%s: last time %g with %d nodes, want 1 and %d\n", file, tl, n, nodes; exit 1 }
      for (k in u1) {
        e1 = u1[k] - (0.04 * x[k] + 0.02 * y[k]); e2 = u2[k] - (0.01 * x[k] + 0.03 * y[k])
        e = (e1 < 0 ? -e1 : e1) + (e2 < 0 ? -e2 : e2) + (u3[k] < 0 ? -u3[k] : u3[k]); if (e > emax) { emax = e; kmax = k }
      }
      if (!(emax <= 1e-9 * 0.06)) { printf "%s: node %d off the linear field by %.3g m\n", file, kmax, emax; exit 1 }
    }' "$inp" "$T/o-$1/history-SKIN.csv" || fail "patch test"
}
check square2-tri6.inp CPS6 M3D6
check square2-quad8.inp CPS8 M3D8
if command -v gmsh > /dev/null 2>&1 && gmsh --version 2>&1 | grep -q '^4\.8\.'; then
  (cd "$T" && cp "$OLDPWD/$F/square2.geo" . &&
   gmsh -2 -format inp -setnumber Mesh.SaveGroupsOfNodes 1 square2.geo -o square2-tri6.inp > gmsh.log 2>&1 &&
   gmsh -2 -format inp -setnumber Mesh.SaveGroupsOfNodes 1 -setnumber quad 1 square2.geo -o square2-quad8.inp >> gmsh.log 2>&1) ||
    fail "gmsh: $(tail -3 "$T/gmsh.log")"
  cmp -s "$T/square2-tri6.inp" "$F/square2-tri6.inp" && cmp -s "$T/square2-quad8.inp" "$F/square2-quad8.inp" ||
    fail "square2.geo no longer makes the committed square2-*.inp (gmsh $(gmsh --version 2>&1))"
fi
exit 0
