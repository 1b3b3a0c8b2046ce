# Opens a VEDO contact-network sidecar (<run>-contacts.xmf) with ParaView's
# XDMF reader and checks the last time step: two blocks (the half lines from
# the first and from the second body), each with M line cells of two points
# and the cell arrays force (3), normal (3), overlap (1), group (1); the first
# block's second points and the second block's first points are the contact
# points, and no line ends at one of the given wall reference points.
#
#   pvpython pvpython_contacts_check.py run-contacts.xmf M [x,y,z ...]
import sys

from paraview import servermanager
from paraview.simple import UpdatePipeline, XDMFReader

path, m = sys.argv[1], int(sys.argv[2])
walls = [tuple(float(v) for v in a.split(",")) for a in sys.argv[3:]]
reader = XDMFReader(FileNames=[path])
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
fail = []
blocks = []


def leaves(d):
    if d is None:
        return
    if d.IsA("vtkMultiBlockDataSet"):
        for b in range(d.GetNumberOfBlocks()):
            yield from leaves(d.GetBlock(b))
    else:
        yield d


blocks = list(leaves(data))
if len(blocks) != 2:
    fail.append("%d blocks, expected 2 (the two halves)" % len(blocks))
for n, d in enumerate(blocks):
    if d.GetNumberOfCells() != m:
        fail.append("block %d: %d cells, expected %d" % (n, d.GetNumberOfCells(), m))
    for c in range(d.GetNumberOfCells()):
        cell = d.GetCell(c)
        if cell.GetNumberOfPoints() != 2:
            fail.append("block %d cell %d has %d points" % (n, c, cell.GetNumberOfPoints()))
            continue
        for k in range(2):
            p = d.GetPoint(cell.GetPointId(k))
            for w in walls:
                if max(abs(p[i] - w[i]) for i in range(3)) < 1e-12:
                    fail.append("block %d line %d ends at the wall point %s" % (n, c, w))
    cd = d.GetCellData()
    for name, comps in (("force", 3), ("normal", 3), ("overlap", 1), ("group", 1)):
        a = cd.GetArray(name)
        if a is None or a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != m:
            fail.append("block %d: cell array %s missing or misshapen" % (n, name))
if len(blocks) == 2 and not fail:
    # Both halves meet at the contact point (up to a periodic shift).
    for c in range(m):
        a = blocks[0].GetPoint(blocks[0].GetCell(c).GetPointId(1))
        b = blocks[1].GetPoint(blocks[1].GetCell(c).GetPointId(0))
        if sum(1 for i in range(3) if abs(a[i] - b[i]) > 1e-9) > 1:
            fail.append("line %d: halves meet at %s and %s" % (c, a, b))
print("\n".join(fail) if fail else "ok: %d contacts as two half lines each at t=%g" % (m, times[-1]))
sys.exit(1 if fail else 0)
