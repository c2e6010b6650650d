#!/bin/sh
# t702_vtk_paraview: a run's frames as ParaView reads them, checked with VTK's own readers
# (python3-vtk9; tools/install-deps.sh installs it; without it the test skips with a note).
# The deck: in a tilted plane (local axes e1 = (0.6, 0.8, 0), e2 = (-0.8 c, 0.6 c, s), 30
# degrees out of the xy plane) a 2 x 2 M3D4 patch, one M3D9, two M3D3, two M3D8 side by side and
# two M3D6 (a square cut along its diagonal), every node but four (the M3D4 patch's and the
# M3D9's centres, the M3D8 pair's shared mid-side node and the M3D6 pair's shared diagonal
# mid-node: free, interior to their patches) moved by
# the uniform in-plane deformation
# F = [[1.1, 0.05], [0, 1.05]] (local frame), plus a fixed T3D2 stretched by 4 %, solved by a
# *STATIC step of 3 increments of 0.1.
#  - Points are the reference coordinates; Points + 1 x U (Warp By Vector, scale 1, computed by
#    vtkWarpVector) equals the point array x and the deformed positions of the deck's motion,
#    to 1e-14 (the free nodes to Newton's tolerance, 1e-9: the patch test of each type);
#  - the cells are VTK_QUAD, VTK_BIQUADRATIC_QUAD, VTK_TRIANGLE, VTK_LINE, VTK_QUADRATIC_QUAD and
#    VTK_QUADRATIC_TRIANGLE, element_type 1, 2, 0, 3, 6, 5 (kernel_type_code);
#  - run.pvd lists 4 frames at 0, 0.1, 0.2, 0.3 written as such (the run's sum of increments is
#    0.30000000000000004), and each piece's TimeValue holds the same numbers;
#  - the last frame's cauchy_stress (the cells' active tensor, 6 components XX YY ZZ XY YZ XZ)
#    of every membrane cell equals the analytic Cauchy stress F S F^T / det F of the plane-stress
#    SVK law, pushed to 3-D by [e1 e2], to 1e-9 relative; green_lagrange_strain equals
#    (F^T F - I)/2 pushed by [e1 e2]; the cable's stress is E Eg (l/L) t (x) t; the
#    wrinkle_fraction is (1, 0, 0) for all (taut).
. tests/lib/common.sh
PY=""
for py in python3 /usr/bin/python3; do   # a pyenv python3 first in PATH may lack Debian's VTK
  "$py" -c 'import vtkmodules.vtkIOXML, vtkmodules.vtkFiltersGeneral' 2>/dev/null && { PY=$py; break; }
done
[ -n "$PY" ] || { echo "python3-vtk9 missing (tools/install-deps.sh)"; exit 77; }
"$PY" - "$T/p.inp" <<'EOF_GEN' || fail "deck generation"
import math, sys
c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
e1 = (0.6, 0.8, 0.0); e2 = (-0.8 * c, 0.6 * c, s)
F = ((1.1, 0.05), (0.0, 1.05))
def at(s1, s2):
    return [s1 * e1[i] + s2 * e2[i] for i in range(3)]
def disp(s1, s2):
    d1 = (F[0][0] - 1) * s1 + F[0][1] * s2; d2 = (F[1][1] - 1) * s2
    return [d1 * e1[i] + d2 * e2[i] for i in range(3)]
# node id -> (s1, s2) on the plane; FREE: the interior nodes (the others follow F)
pts, FREE = {}, (5, 29, 47, 69)
for j in range(3):            # the M3D4 patch (2 x 2) and the M3D9 (one, nodes 21-29)
    for i in range(3):
        pts[1 + i + 3 * j] = (0.5 * i, 0.5 * j)
for n, (i, j) in zip(range(21, 30), [(0, 0), (2, 0), (2, 2), (0, 2), (1, 0), (2, 1), (1, 2), (0, 1), (1, 1)]):
    pts[n] = (2 + 0.5 * i, 0.5 * j)     # Abaqus order: corners, mid-edges 1-2, 2-3, 3-4, 4-1, centre
for n, (i, j) in zip(range(31, 35), [(0, 0), (1, 0), (1, 1), (0, 1)]):
    pts[n] = (4 + i, j)                 # two M3D3, no interior node
Q8 = [(i, j) for j in range(3) for i in range(5) if not (j == 1 and i % 2)]   # 5 x 3 lattice, no centres
for n, (i, j) in zip(range(41, 41 + len(Q8)), Q8):
    pts[n] = (5.5 + 0.5 * i, 0.5 * j)   # two M3D8 (M3D9's order without the centre), 47 shared
q8 = {ij: n for n, ij in zip(range(41, 41 + len(Q8)), Q8)}
def q8elem(i0):
    return [q8[(i0 + a, b)] for a, b in [(0, 0), (2, 0), (2, 2), (0, 2), (1, 0), (2, 1), (1, 2), (0, 1)]]
for n, (i, j) in zip(range(61, 70), [(0, 0), (2, 0), (2, 2), (0, 2), (1, 0), (2, 1), (1, 2), (0, 1), (1, 1)]):
    pts[n] = (8 + 0.5 * i, 0.5 * j)     # two M3D6 on a square's 3 x 3 lattice (69 the centre)
out = ["*NODE, NSET=ALL"]
for n, (s1, s2) in sorted(pts.items()):
    out.append("%d, %s" % (n, ", ".join(repr(v) for v in at(s1, s2))))
out += ["10, 0, 0, -1", "11, 0.3, 0.4, -1"]
out.append("*ELEMENT, TYPE=M3D4, ELSET=SKIN")
k = 1
for j in range(2):
    for i in range(2):
        c0 = 1 + i + 3 * j
        out.append("%d, %d, %d, %d, %d" % (k, c0, c0 + 1, c0 + 4, c0 + 3)); k += 1
out += ["*ELEMENT, TYPE=M3D9, ELSET=SKIN", "6, 21, 22, 23, 24, 25, 26, 27, 28, 29",
        "*ELEMENT, TYPE=M3D3, ELSET=SKIN", "7, 31, 32, 33", "8, 31, 33, 34",
        "*ELEMENT, TYPE=M3D8, ELSET=SKIN", "9, " + ", ".join(map(str, q8elem(0))), "10, " + ", ".join(map(str, q8elem(2))),
        "*ELEMENT, TYPE=M3D6, ELSET=SKIN", "12, 61, 62, 63, 65, 66, 69", "13, 61, 63, 64, 69, 67, 68"]
out += ["*ELEMENT, TYPE=T3D2, ELSET=LINE", "5, 10, 11",
        "*MATERIAL, NAME=FABRIC", "*ELASTIC", "1e6, 0.3", "*DENSITY", "100", "*NO COMPRESSION",
        "*MEMBRANE SECTION, ELSET=SKIN, MATERIAL=FABRIC", "0.001",
        "*MATERIAL, NAME=KEVLAR", "*ELASTIC", "1e9, 0.3", "*DENSITY", "1400", "*NO COMPRESSION",
        "*SOLID SECTION, ELSET=LINE, MATERIAL=KEVLAR", "1e-6",
        "*BOUNDARY", "10, 1, 3"]
for n, (s1, s2) in sorted(pts.items()):
    if n in FREE: continue
    for d, v in enumerate(disp(s1, s2)):
        out.append("%d, %d, %d, %r" % (n, d + 1, d + 1, v))
for d, v in enumerate((0.012, 0.016, 0.0)):
    out.append("11, %d, %d, %r" % (d + 1, d + 1, v))
out += ["*SOLVER, NEWTON TOL=1e-12, GMRES TOL=1e-14", "*OUTPUT, FREQUENCY=1",
        "*STEP", "*STATIC", "0.1, 0.3", "*END STEP"]
open(sys.argv[1], "w").write("\n".join(out) + "\n")
EOF_GEN
"$PARASOL" run "$T/p.inp" --quiet --out "$T/p" > "$T/log" 2>&1 || { cat "$T/log"; fail "run failed"; }
"$PY" - "$T/p" <<'EOF_CHECK' || exit 1
import math, re, sys
from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader
from vtkmodules.vtkFiltersGeneral import vtkWarpVector
out = sys.argv[1]
bad = []
c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
e1 = (0.6, 0.8, 0.0); e2 = (-0.8 * c, 0.6 * c, s)
F = ((1.1, 0.05), (0.0, 1.05))
E, nu = 1e6, 0.3
# run.pvd: the frame times as written
pvd = open(out + "/run.pvd").read()
shown = re.findall(r'timestep="([^"]*)"', pvd)
if shown != ["0", "0.1", "0.2", "0.3"]:
    bad.append("run.pvd times %s, want 0 0.1 0.2 0.3" % shown)
def read(k):
    r = vtkXMLPUnstructuredGridReader(); r.SetFileName("%s/frames/frame-%06d.pvtu" % (out, k)); r.Update()
    return r.GetOutput()
for k in range(4):
    r = vtkXMLUnstructuredGridReader(); r.SetFileName("%s/frames/frame-%06d-r0000.vtu" % (out, k)); r.Update()
    tv = r.GetOutput().GetFieldData().GetArray("TimeValue")
    if tv is None or tv.GetValue(0) != [0, 0.1, 0.2, 0.3][k]:
        bad.append("frame %d: TimeValue %r" % (k, tv and tv.GetValue(0)))
g = read(3)
# Warp By Vector of U at scale 1 = x = the deck's motion
w = vtkWarpVector(); w.SetInputData(g); w.SetInputArrayToProcess(0, 0, 0, 0, "U"); w.SetScaleFactor(1.0); w.Update()
wg = w.GetOutput()
x = g.GetPointData().GetArray("x"); ids = g.GetPointData().GetArray("node_id")
def motion(p):   # deformed position of reference point p on the patch or the cable
    if abs(p[2] + 1) < 1e-12:
        return (0.0, 0.0, -1.0) if p[0] == 0 else (0.312, 0.416, -1.0)
    s1 = sum(p[i] * e1[i] for i in range(3)); s2 = sum(p[i] * e2[i] for i in range(3))
    d1 = (F[0][0] - 1) * s1 + F[0][1] * s2; d2 = (F[1][1] - 1) * s2
    return tuple(p[i] + d1 * e1[i] + d2 * e2[i] for i in range(3))
eid = g.GetCellData().GetArray("element_id"); etc = g.GetCellData().GetArray("element_type")
want_cell = {1: (9, 1), 2: (9, 1), 3: (9, 1), 4: (9, 1), 6: (28, 2), 7: (5, 0), 8: (5, 0), 5: (3, 3),
             9: (23, 6), 10: (23, 6), 12: (22, 5), 13: (22, 5)}
for e in range(g.GetNumberOfCells()):
    got = (g.GetCellType(e), etc.GetValue(e))
    if want_cell.get(eid.GetValue(e)) != got:
        bad.append("element %d: VTK cell type, element_type %s, want %s" % (eid.GetValue(e), got, want_cell.get(eid.GetValue(e))))
if g.GetNumberOfPoints() != 46 or g.GetNumberOfCells() != 12 or x is None:
    bad.append("%d points, x %s" % (g.GetNumberOfPoints(), x))
else:
    for i in range(g.GetNumberOfPoints()):
        P, W, xi, m = g.GetPoint(i), wg.GetPoint(i), x.GetTuple3(i), motion(g.GetPoint(i))
        tol = 1e-9 if ids.GetValue(i) in (5, 29, 47, 69) else 1e-14
        if max(abs(W[k] - xi[k]) for k in range(3)) > 1e-15 or max(abs(W[k] - m[k]) for k in range(3)) > tol:
            bad.append("node %d: warped %s, x %s, the deck's motion %s" % (ids.GetValue(i), W, xi, m))
# analytic stress and strain of the patch
C = [[sum(F[k][a] * F[k][b] for k in range(2)) for b in range(2)] for a in range(2)]
Eg = [[0.5 * (C[a][b] - (a == b)) for b in range(2)] for a in range(2)]
cc = E / (1 - nu * nu)
S11 = cc * (Eg[0][0] + nu * Eg[1][1]); S22 = cc * (Eg[1][1] + nu * Eg[0][0]); S12 = cc * (1 - nu) * Eg[0][1]
S = [[S11, S12], [S12, S22]]
J = F[0][0] * F[1][1] - F[0][1] * F[1][0]
sl = [[sum(F[a][k] * S[k][l] * F[b][l] for k in range(2) for l in range(2)) / J for b in range(2)] for a in range(2)]
Q = [e1, e2]
def push(T):
    return [[sum(Q[a][i] * T[a][b] * Q[b][j] for a in range(2) for b in range(2)) for j in range(3)] for i in range(3)]
def six(M):
    return [M[0][0], M[1][1], M[2][2], M[0][1], M[1][2], M[0][2]]
want_sig, want_eps = six(push(sl)), six(push(Eg))
lam = 1.04; Ec = (lam * lam - 1) / 2; t = (0.6, 0.8, 0.0)   # the cable's Green strain
cab_sig = six([[1e9 * Ec * lam * t[i] * t[j] for j in range(3)] for i in range(3)])
cab_eps = six([[Ec * t[i] * t[j] for j in range(3)] for i in range(3)])
cd = g.GetCellData()
sig, eps, wf, et = cd.GetArray("cauchy_stress"), cd.GetArray("green_lagrange_strain"), cd.GetArray("wrinkle_fraction"), cd.GetArray("element_type")
if cd.GetTensors() is None or cd.GetTensors().GetName() != "cauchy_stress":
    bad.append("cauchy_stress is not the active tensor")
if sig is None or sig.GetNumberOfComponents() != 6 or [sig.GetComponentName(k) for k in range(6)] != ["XX", "YY", "ZZ", "XY", "YZ", "XZ"]:
    bad.append("cauchy_stress: not 6 named components")
else:
    for e in range(g.GetNumberOfCells()):
        cable = et.GetValue(e) == 3
        ws, we = (cab_sig, cab_eps) if cable else (want_sig, want_eps)
        gs, ge = sig.GetTuple(e), eps.GetTuple(e)
        ss, se = max(abs(v) for v in ws), max(abs(v) for v in we)
        if max(abs(gs[k] - ws[k]) for k in range(6)) > 1e-9 * ss:
            bad.append("cell %d stress %s, analytic %s" % (e, gs, ws))
        if max(abs(ge[k] - we[k]) for k in range(6)) > 1e-9 * se:
            bad.append("cell %d strain %s, analytic %s" % (e, ge, we))
        if wf.GetTuple3(e) != (1.0, 0.0, 0.0):
            bad.append("cell %d wrinkle_fraction %s, want all taut" % (e, wf.GetTuple3(e)))
for b in bad:
    print("t702_vtk_paraview:", b)
sys.exit(1 if bad else 0)
EOF_CHECK
