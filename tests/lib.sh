# lib.sh: helpers for the shell tests (sourced). PARASOL is the binary under test.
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
