# Opens a VEDO XDMF sidecar with ParaView's readers and checks what a user
# would see at the last time step: the number of points, the point arrays and
# (optionally) the positions.
#
#   pvpython pvpython_check.py run.xmf N T [x y z of the first point at the last step]
#
# Exit status 0 when ParaView's XDMF (v2) reader, the one the sidecar is
# written for, reads it right. The Xdmf3 readers do not take the Xdmf2
# HyperSlab items (ParaView 5.11: 0 points); their result is only reported.
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline, XDMFReader

try:
    from paraview.simple import Xdmf3ReaderS
except ImportError:  # older ParaView without the Xdmf3 readers
    Xdmf3ReaderS = None

path, n, t = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
first = [float(v) for v in sys.argv[4:7]] if len(sys.argv) >= 7 else None
expected = {"radius": 1, "diameter": 1, "id": 1, "group": 1, "model": 1, "shape": 1, "velocity": 3,
            "angular_velocity": 3, "orientation": 4}


def check(name, reader):
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    if t > 1 and len(times) != t:
        return "%s: %d time steps, expected %d" % (name, len(times), t)
    last = times[-1] if times else 0.0
    UpdatePipeline(time=last, proxy=reader)
    data = servermanager.Fetch(reader)
    # Temporal collections may come back as a multiblock of one grid.
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    if data.GetNumberOfPoints() != n:
        return "%s: %d points, expected %d" % (name, data.GetNumberOfPoints(), n)
    pd = data.GetPointData()
    for array, comps in expected.items():
        a = pd.GetArray(array)
        if a is None:
            return "%s: no point array %s (has %s)" % (
                name, array, [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())])
        if a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != n:
            return "%s: array %s is %dx%d" % (
                name, array, a.GetNumberOfTuples(), a.GetNumberOfComponents())
    if first is not None:
        p = data.GetPoint(0)
        if max(abs(p[i] - first[i]) for i in range(3)) > 1e-12:
            return "%s: first point %s, expected %s" % (name, p, first)
    # The name tables as field data: "group: NAME" = index, for every index used.
    fd = data.GetFieldData()
    names = {}
    for i in range(fd.GetNumberOfArrays()):
        kind, _, label = (fd.GetArrayName(i) or "").partition(": ")
        if label:
            names[(kind, int(fd.GetArray(i).GetTuple1(0)))] = label
    for kind in ("group", "model", "shape"):
        a = pd.GetArray(kind)
        for k in range(a.GetNumberOfTuples()):
            if (kind, int(a.GetTuple1(k))) not in names:
                return "%s: no field-data name for %s %d (has %s)" % (
                    name, kind, int(a.GetTuple1(k)), sorted(names.items()))
    q = pd.GetArray("orientation").GetTuple4(0)
    if abs(sum(c * c for c in q) - 1) > 1e-9:
        return "%s: orientation %s is not a unit quaternion" % (name, q)
    r, d = pd.GetArray("radius"), pd.GetArray("diameter")
    if abs(d.GetValue(0) - 2 * r.GetValue(0)) > 1e-12:
        return "%s: diameter is not twice the radius" % name
    print("%s: ok, %d points at t=%g, %d steps, names %s" % (name, n, last, len(times),
                                                           sorted(names.values())))
    return None


readers = [("XDMFReader", XDMFReader(FileNames=[path]))]
if Xdmf3ReaderS is not None:
    readers.append(("Xdmf3ReaderS", Xdmf3ReaderS(FileName=[path])))
failures = []
for name, reader in readers:
    msg = check(name, reader)
    if msg:
        print(msg if name == "XDMFReader" else "note (not required): " + msg)
        if name == "XDMFReader":
            failures.append(msg)
sys.exit(1 if failures else 0)
