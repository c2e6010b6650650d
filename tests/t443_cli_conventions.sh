# t443_cli_conventions: the command line by convention (issue 23).
#   - `--help`, `-h` and each command's `--help` / `-h` (run, gen, gen SCENE, partition,
#     calibrate) exit 0 with their usage on stdout and nothing on stderr; run's names
#     --progress and the exit codes; gen SCENE's lists that scene's keys;
#   - usage errors (no command, an unknown one, a command without its operand, an unknown
#     option, gen's unknown key) exit 64 with the message and the command's usage on stderr;
#   - --opt=value is --opt value: gen writes the same bytes, partition prints the same table,
#     run writes its history under --out=DIR;
#   - --version names the version, the commit (a `git describe` of this checkout, "unknown" for a
#     copy without .git), the compiler and flags, and MPI, METIS, hwloc and hypre with the
#     versions of the headers built against.
. tests/lib/common.sh
for args in "--help" "-h" "run --help" "run -h" "gen --help" "gen airbag --help" "gen hencky -h" \
            "partition --help" "calibrate --help" "calibrate -h"; do
  # shellcheck disable=SC2086
  "$PARASOL" $args > "$T/out" 2> "$T/err"
  rc=$?
  [ $rc -eq 0 ] || fail "'$args': exit $rc, want 0"
  [ -s "$T/err" ] && fail "'$args': stderr: $(head -2 "$T/err")"
  grep -q "^usage: parasol" "$T/out" || fail "'$args': no usage on stdout: $(head -2 "$T/out")"
done
"$PARASOL" run --help > "$T/out"
grep -q -- "--progress" "$T/out" || fail "run --help does not name --progress"
grep -q "^Exit codes: 0 success; 1 bad input" "$T/out" || fail "run --help gives no exit codes"
grep -q "64 usage error" "$T/out" || fail "run --help does not give the usage exit code"
"$PARASOL" gen airbag --help > "$T/out"
grep -q -- "--steps" "$T/out" || fail "gen airbag --help lacks --steps"
grep -q "^  hencky" "$T/out" && fail "gen airbag --help lists other scenes"

usage_error() { # LABEL PATTERN USAGE args...
  label=$1; pat=$2; use=$3; shift 3
  "$PARASOL" "$@" > "$T/out" 2> "$T/err"
  rc=$?
  [ $rc -eq 64 ] || fail "$label: exit $rc, want 64"
  grep -q "^parasol: .*$pat" "$T/err" || fail "$label: no '$pat' in: $(head -3 "$T/err")"
  grep -q "^usage: parasol $use" "$T/err" || fail "$label: no 'usage: parasol $use' in: $(head -5 "$T/err")"
  [ -s "$T/out" ] && fail "$label: stdout: $(head -2 "$T/out")"
}
usage_error "no command" "no command given" "COMMAND"
usage_error "unknown command" "unknown command 'frobnicate'" "COMMAND" frobnicate
usage_error "run without a deck" "run needs a deck file" "run DECK" run
usage_error "run, unknown option" "unknown option '--fast'" "run DECK" run x.inp --fast
usage_error "partition without --parts" "partition needs --parts" "partition DECK" partition x.inp
usage_error "calibrate, unknown option" "calibrate: unknown option '--bogus'" "calibrate" calibrate --bogus
usage_error "gen without a scene" "gen needs a scene name" "gen SCENE" gen
usage_error "gen, unknown key" "gen airbag: unknown key '--size'" "gen airbag" gen airbag --size 3

"$PARASOL" gen airbag --n 4 --steps 2 > "$T/a.inp" || fail "gen airbag"
"$PARASOL" gen airbag --n=4 --steps=2 > "$T/b.inp" || fail "gen airbag --n=4 --steps=2"
cmp -s "$T/a.inp" "$T/b.inp" || fail "gen airbag --n=4 --steps=2 differs from --n 4 --steps 2"
"$PARASOL" partition "$T/a.inp" --parts 2 --strategy block > "$T/p1" || fail "partition"
"$PARASOL" partition "$T/a.inp" --parts=2 --strategy=block > "$T/p2" || fail "partition --parts=2"
cmp -s "$T/p1" "$T/p2" || fail "partition --parts=2 --strategy=block differs"
"$PARASOL" run "$T/a.inp" --out="$T/o" --threads=1 --quiet 2> "$T/err" || fail "run --out=DIR: $(cat "$T/err")"
[ -s "$T/o/history-CENTER.csv" ] || fail "run --out=$T/o: no history there ($(ls "$T"))"

"$PARASOL" --version > "$T/v" 2> "$T/err" || fail "--version: exit $?"
ver=$(sed -n 's/^#define PARASOL_VERSION "\(.*\)"/\1/p' src/types.h)
[ "$(head -1 "$T/v")" = "parasol $ver" ] || fail "--version first line '$(head -1 "$T/v")', want 'parasol $ver'"
for k in commit compiler flags MPI METIS hwloc hypre; do
  grep -q "^  $k: " "$T/v" || fail "--version has no '$k:' line: $(cat "$T/v")"
done
commit=$(sed -n 's/^  commit: *//p' "$T/v")
# in a checkout: a commit of this repository (git describe's form; HEAD when built at HEAD,
# an older one when the binary was built before the last commit)
if [ "$(git rev-parse --show-toplevel 2>/dev/null)" = "$PWD" ]; then
  git rev-parse -q --verify "${commit%-dirty}^{commit}" > /dev/null || fail "--version commit '$commit' is no commit of this checkout"
fi
grep -q "^  flags: .*-std=c11" "$T/v" || fail "--version flags: $(grep flags "$T/v")"
m=$(awk '/define METIS_VER_MAJOR/ { a = $3 } /define METIS_VER_MINOR/ { b = $3 } /define METIS_VER_SUBMINOR/ { c = $3 } END { print a "." b "." c }' /usr/include/metis.h)
grep -q "^  METIS: *$m " "$T/v" || fail "--version METIS: $(grep METIS "$T/v"), metis.h says $m"
h=$(sed -n 's/^#define HYPRE_RELEASE_VERSION "\(.*\)"/\1/p' /usr/include/hypre/HYPRE_config.h)
grep -q "^  hypre: .*(built against $h)" "$T/v" || fail "--version hypre: $(grep hypre "$T/v"), HYPRE_config.h says $h"
if command -v ompi_info > /dev/null 2>&1; then
  grep -q "^  MPI: *Open MPI v" "$T/v" || fail "--version MPI: $(grep MPI: "$T/v")"
fi
# a copy of the sources without .git: the commit is "unknown"
mkdir "$T/copy" && cp Makefile "$T/copy/" && id=$(make -s -C "$T/copy" commit-id) || fail "make commit-id"
[ "$id" = unknown ] || fail "a copy without .git: commit '$id', want 'unknown'"
exit 0
