# experiments/opening/common.sh: sourced by run.sh and airbag.sh (from this folder) — the binary,
# the MPI environment, the run's provenance, a scratch folder and the timed run.
#   P        the parasol binary (PARASOL, default ../../build/parasol)
#   NP       ranks (default 2)
#   commit, host, now   for the results rows
#   W        a scratch folder (mktemp, prefix $1 of the caller's `scratch`), removed at exit
#            unless KEEP is set (then its path is printed on stderr)
#   run NAME DECK [ARGS...]   mpirun -np NP parasol run DECK --out W/NAME --timing-json
#            W/NAME.json ARGS, its output in W/NAME.log, exit status in W/NAME.rc and wall
#            seconds in W/NAME.wall
#   count JSON KEY   an integer of the timing JSON's "counts"
P=${PARASOL:-../../build/parasol}
NP=${NP:-2}
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
host="$(nproc) cores; $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1)"
now=$(date -u +%Y-%m-%dT%H:%MZ)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=PASSIVE
scratch() {
  W=$(mktemp -d "/tmp/$1.XXXXXX")
  if [ -n "${KEEP:-}" ]; then echo "run directories: $W" >&2; else trap 'rm -rf "$W"' EXIT; fi
}
run() {
  _n=$1; _d=$2; shift 2
  _t0=$(date +%s.%N)
  mpirun --oversubscribe -np "$NP" "$P" run "$_d" --out "$W/$_n" --timing-json "$W/$_n.json" "$@" > "$W/$_n.log" 2>&1
  echo $? > "$W/$_n.rc"
  echo "$(date +%s.%N) - $_t0" | bc > "$W/$_n.wall"
}
count() { tr -d '\n ' < "$1" | sed -n "s/.*\"counts\":{[^}]*\"$2\":\([0-9]*\).*/\1/p"; }
