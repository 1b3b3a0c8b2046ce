# Opens a VEDO contact-network sidecar (<run>-contacts.xmf) with ParaView's
# XDMF reader and checks the last time step: N points, M line cells of two
# points each, and the cell arrays force (3), normal (3), overlap (1).
#
#   pvpython pvpython_contacts_check.py run-contacts.xmf N M
import sys

from paraview import servermanager
from paraview.simple import UpdatePipeline, XDMFReader

path, n, m = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = XDMFReader(FileNames=[path])
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
if data.IsA("vtkMultiBlockDataSet"):
    data = data.GetBlock(0)
fail = []
if data.GetNumberOfPoints() != n:
    fail.append("%d points, expected %d" % (data.GetNumberOfPoints(), n))
if data.GetNumberOfCells() != m:
    fail.append("%d cells, expected %d" % (data.GetNumberOfCells(), m))
for c in range(data.GetNumberOfCells()):
    if data.GetCell(c).GetNumberOfPoints() != 2:
        fail.append("cell %d has %d points" % (c, data.GetCell(c).GetNumberOfPoints()))
cd = data.GetCellData()
for name, comps in (("force", 3), ("normal", 3), ("overlap", 1)):
    a = cd.GetArray(name)
    if a is None or a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != m:
        fail.append("cell array %s missing or misshapen" % name)
print("\n".join(fail) if fail else "ok: %d points, %d lines at t=%g" % (n, m, times[-1]))
sys.exit(1 if fail else 0)
