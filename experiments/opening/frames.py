# experiments/opening/frames.py OUT DIR T1 T2 ...: the frames of a parasol run nearest to the
# given times, read as ParaView reads them (VTK's XML readers on OUT/run.pvd's .pvtu files), as
# gnuplot line data: DIR/frame-K.dat holds the canopy's element edges (through the M3D9 mid-side
# nodes) and the lines, in the current coordinates (point array "x"), one polyline per block;
# DIR/frames.txt one row per frame written: K, the frame's time, its file.
# Needs VTK's Python module (Debian: python3-vtk9, for /usr/bin/python3).
import sys
import xml.dom.minidom
import vtk

out, dest, want = sys.argv[1], sys.argv[2], [float(t) for t in sys.argv[3:]]
pvd = xml.dom.minidom.parse(out + "/run.pvd")
sets = [(float(d.getAttribute("timestep")), d.getAttribute("file")) for d in pvd.getElementsByTagName("DataSet")]
if not sets:
    sys.exit("frames.py: %s/run.pvd lists no frames" % out)
# cell edges as node-index paths: VTK_LINE, VTK_TRIANGLE, VTK_QUAD, VTK_QUADRATIC_TRIANGLE,
# VTK_QUADRATIC_QUAD, VTK_BIQUADRATIC_QUAD (corners, then mid-sides, as parasol writes them)
EDGES = {3: [[0, 1]], 5: [[0, 1, 2, 0]], 9: [[0, 1, 2, 3, 0]], 22: [[0, 3, 1, 4, 2, 5, 0]],
         23: [[0, 4, 1, 5, 2, 6, 3, 7, 0]], 28: [[0, 4, 1, 5, 2, 6, 3, 7, 0]]}
rows = []
for k, t in enumerate(want):
    tf, f = min(sets, key=lambda s: abs(s[0] - t))
    r = vtk.vtkXMLPUnstructuredGridReader()
    r.SetFileName(out + "/" + f)
    r.Update()
    g = r.GetOutput()
    x = g.GetPointData().GetArray("x")
    if x is None:
        sys.exit("frames.py: %s has no point array x" % f)
    with open("%s/frame-%d.dat" % (dest, k), "w") as o:
        for c in range(g.GetNumberOfCells()):
            cell = g.GetCell(c)
            for path in EDGES.get(cell.GetCellType(), []):
                for i in path:
                    p = x.GetTuple3(cell.GetPointId(i))
                    o.write("%.6g %.6g %.6g\n" % p)
                o.write("\n")
    rows.append("%d %.6g %s" % (k, tf, f))
with open(dest + "/frames.txt", "w") as o:
    o.write("\n".join(rows) + "\n")
