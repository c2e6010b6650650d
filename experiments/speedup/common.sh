# common.sh: sourced by the experiments' run.sh — paths, MPI environment, jq, JSON extraction.
root=${root:-$(cd "$(dirname "$0")/../.." && pwd)}
PARASOL=${PARASOL:-$root/build/parasol}
[ -x "$PARASOL" ] || { echo "$0: $PARASOL not built (make -j2 build/parasol)" >&2; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# the caller's OMP_WAIT_POLICY, if any, is what prun uses
PRUN_WAIT_POLICY=${OMP_WAIT_POLICY:-}
export OMP_WAIT_POLICY=PASSIVE OMPI_MCA_mpi_yield_when_idle=1
if ! command -v jq >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then apt-get install -y jq >/dev/null 2>&1 || true; fi
  command -v jq >/dev/null 2>&1 || { echo "$0: needs jq (apt-get install jq)" >&2; exit 1; }
fi
# prun P THREADS ARGS...: parasol run on P ranks (mpirun --oversubscribe when P > 1). Idle
# OpenMP threads spin (OMP_WAIT_POLICY=ACTIVE) when P x THREADS fits the cores, and sleep
# (PASSIVE) when ranks share cores: one rank x 2 threads on the airbag's first 20
# increments, 15.6 s against 19.3 s (docs/EXPERIMENTS.md §6). OMP_WAIT_POLICY set by the
# caller wins.
prun() {
  _p=$1; _t=$2; shift 2
  _w=${PRUN_WAIT_POLICY:-}
  [ -n "$_w" ] || { if [ $((_p * _t)) -le "$(nproc)" ]; then _w=ACTIVE; else _w=PASSIVE; fi; }
  if [ "$_p" = 1 ]; then OMP_WAIT_POLICY=$_w OMP_NUM_THREADS=$_t "$PARASOL" run "$@" --threads "$_t"
  else OMP_WAIT_POLICY=$_w OMP_NUM_THREADS=$_t mpirun --oversubscribe -np "$_p" "$PARASOL" run "$@" --threads "$_t"; fi
}
# jphase FILE NAME FIELD: a phase's field (cpu_max, wall_max, calls, ...)
jphase() { jq -r --arg n "$2" --arg f "$3" '.phases[] | select(.name == $n) | .[$f]' "$1"; }
# jcount FILE NAME: a counter
jcount() { jq -r --arg n "$2" '.counts[$n]' "$1"; }
load1() { cut -d' ' -f1 /proc/loadavg; }
# smpirun_b ARGS...: smpirun with SimGrid's compute bursts timed on the wall clock
# (BURST_CLOCK=wall, the default: LD_PRELOAD of build-smpi/burstclock.so, whose source says
# why) or on SimGrid's own thread CPU-time clock (BURST_CLOCK=cpu)
BURST_CLOCK=${BURST_CLOCK:-wall}
smpirun_b() {
  case $BURST_CLOCK in
    wall) [ -f "$root/build-smpi/burstclock.so" ] || { echo "$0: build-smpi/burstclock.so not built (make smpi)" >&2; return 1; }
          LD_PRELOAD=$root/build-smpi/burstclock.so smpirun "$@" ;;
    cpu) smpirun "$@" ;;
    *) echo "$0: BURST_CLOCK=$BURST_CLOCK: wall or cpu" >&2; return 1 ;;
  esac
}
# smpi_hosts PLATFORM_XML: the platform's hosts, in order, one per line (its first <cluster>:
# prefix + radical 0-N + suffix), one rank per host for smpirun's -hostfile
smpi_hosts() {
  sed -n 's/.*prefix="\([^"]*\)".*radical="0-\([0-9]*\)".*suffix="\([^"]*\)".*/\1 \2 \3/p' "$1" | head -1 |
    { read -r pre last suf; i=0; while [ "$i" -le "$last" ]; do echo "$pre$i$suf"; i=$((i + 1)); done; }
}
# scene_args SCENE: the scene's gen options and window start into args and start (AIRBAG_*,
# G12_*); an unknown scene is a message and a non-zero status.
scene_args() {
  case $1 in airbag) args=$AIRBAG_ARGS; start=$AIRBAG_START ;; g12) args=$G12_ARGS; start=$G12_START ;;
    *) echo "$0: unknown scene $1" >&2; return 1 ;; esac
}
# A scene's measured window can start inside the run (AIRBAG_START, G12_START: increments
# run before it). start_prepare DECK N DIR [RUN OPTIONS...] runs build/parasol on 1 rank
# (Open MPI build, 1 thread) to a checkpoint at increment N and keeps that run's OUT in DIR
# (histories, logs, checkpoint-N), reused while DIR/deck.inp equals DECK; every measured run
# then resumes a copy of DIR (start_copy), on any rank count and in either build, so all the
# rank counts and strategies time the same increments from the same state. The run goes on
# past N to the deck's end (checkpoints are every N, the last two kept): N must exceed a
# third of the deck's increments.
start_ckpt() { printf 'checkpoint-%08d.bin' "$1"; }
start_prepare() {
  _deck=$1; _n=$2; _dir=$3; shift 3
  if [ -s "$_dir/$(start_ckpt "$_n")" ] && cmp -s "$_deck" "$_dir/deck.inp"; then return 0; fi
  rm -rf "$_dir" "$_dir.tmp"; mkdir -p "$_dir.tmp"; cp "$_deck" "$_dir.tmp/deck.inp"
  echo "$0: the start of $(basename "$_deck"): $_n increments on 1 rank, checkpointed ($_dir)" >&2
  OMP_NUM_THREADS=1 "$PARASOL" run "$_dir.tmp/deck.inp" --out "$_dir.tmp" --threads 1 --quiet --checkpoint-every "$_n" "$@" \
    > "$_dir.tmp/start.log" 2>&1 || { echo "$0: the start run failed:" >&2; tail -3 "$_dir.tmp/start.log" >&2; return 1; }
  [ -s "$_dir.tmp/$(start_ckpt "$_n")" ] || { echo "$0: no $(start_ckpt "$_n") (the start must exceed a third of the deck's increments)" >&2; return 1; }
  mv "$_dir.tmp" "$_dir"
}
# start_copy DIR N RUNOUT: a fresh copy of DIR as RUNOUT; prints the --restart option for it
start_copy() {
  rm -rf "$3"; cp -r "$1" "$3"; printf -- '--restart %s/%s' "$3" "$(start_ckpt "$2")"
}
