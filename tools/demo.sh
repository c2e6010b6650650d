#!/bin/sh
# demo.sh: the study's airbag (5000 M3D4, 500 steps of 1e-4 s) on 2 ranks, with the
# timing table at the end. Output in out/demo/ (histories of the two centre nodes, the
# timing JSON); --progress shows one line per step. No solver options: the defaults (nodal
# block Jacobi, Eisenstat-Walker tolerances, the deck's fixed increments); DEMO_ARGS adds
# some (e.g. DEMO_ARGS="--tangent kept", or "--precond jacobi --forcing fixed" for the study's method).
set -e
P=${1:-build/parasol}
NP=${NP:-2}
mkdir -p out/demo
"$P" gen airbag --print 10 > out/demo/airbag.inp
echo "generated out/demo/airbag.inp (the study's airbag in SI units); running on $NP ranks"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_WAIT_POLICY=PASSIVE
mpirun --oversubscribe -np "$NP" "$P" run out/demo/airbag.inp --out out/demo \
  --timing-json out/demo/timing.json ${DEMO_ARGS:-} --progress
echo "centre deflection history: out/demo/history-CENTER.csv; timing JSON: out/demo/timing.json"
