# common.sh: helpers for the shell tests (sourced). PARASOL is the binary under test.
set -u
PARASOL=${PARASOL:-$PWD/build/parasol}
T=$(mktemp -d /tmp/parasol-sh.XXXXXX)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
# json_count FILE KEY: an integer field of the timing JSON's "counts"
json_count() { tr -d '\n ' < "$1" | sed -n "s/.*\"$2\":\([0-9]*\).*/\1/p"; }
# last_row CSV: the last data line
last_row() { tail -n 1 "$1"; }
# close A B TOL: relative agreement of two numbers (awk)
close() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; s = (a < 0 ? -a : a); if (s < 1e-300) s = 1; exit !(d <= t * s) }'; }
# oscillator_model: the model data of a one-dof oscillator (a 1 kg point mass on an elastic
# T3D2 of EA = 1e4 N and L = 1 m along x, tip moving along x only, 1 m/s initial velocity,
# tight Newton and GMRES tolerances; nset END = the tip); the caller appends the step
oscillator_model() {
  cat <<'EOF_OSC'
*NODE, NSET=ALL
1, 0, 0, 0
2, 1, 0, 0
*ELEMENT, TYPE=T3D2, ELSET=BAR
1, 1, 2
*ELEMENT, TYPE=MASS, ELSET=TIP
2, 2
*NSET, NSET=END
2
*MATERIAL, NAME=STEEL
*ELASTIC
1e4, 0
*SOLID SECTION, ELSET=BAR, MATERIAL=STEEL
1
*MASS, ELSET=TIP
1
*BOUNDARY
1, 1, 3
2, 2, 3
*INITIAL CONDITIONS, TYPE=VELOCITY
2, 1, 1
*SOLVER, NEWTON TOL=1e-10, GMRES TOL=1e-13
EOF_OSC
}
