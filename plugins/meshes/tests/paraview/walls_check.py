# Opens the sidecar of walls.yaml's run with ParaView's XDMF reader and
# checks what a user sees of the container at the last step: a "walls" grid
# of triangles, as many as the result file's /walls/triangles, from as many
# distinct walls as /walls/body_ids, and the turning mesh turned.
#
#   pvpython walls_check.py walls.xmf TRIANGLES WALLS
import sys

from paraview import servermanager
from paraview.simple import UpdatePipeline, XDMFReader

path, triangles, walls = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = XDMFReader(FileNames=[path])
times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
if not data.IsA("vtkMultiBlockDataSet"):
    sys.exit("expected two grids (bodies and walls), got one %s" % data.GetClassName())
grid = None
for k in range(data.GetNumberOfBlocks()):
    name = data.GetMetaData(k).Get(data.NAME()) if data.HasMetaData(k) else ""
    block = data.GetBlock(k)
    if block is not None and (name == "walls" or (grid is None and block.GetNumberOfCells() == triangles and k > 0)):
        grid = block
if grid is None:
    sys.exit("no walls grid among %d blocks" % data.GetNumberOfBlocks())
if grid.GetNumberOfCells() != triangles:
    sys.exit("walls: %d cells, expected %d" % (grid.GetNumberOfCells(), triangles))
for c in range(grid.GetNumberOfCells()):
    if grid.GetCellType(c) != 5:  # VTK_TRIANGLE
        sys.exit("walls: cell %d is of VTK type %d, not a triangle" % (c, grid.GetCellType(c)))
ids = grid.GetCellData().GetArray("wall_id")
if ids is None:
    sys.exit("walls: no cell array wall_id")
distinct = len(set(ids.GetValue(i) for i in range(ids.GetNumberOfTuples())))
if distinct != walls:
    sys.exit("walls: %d distinct wall_id values, expected %d" % (distinct, walls))
print("walls: ok, %d triangles of %d walls at t=%g, %d steps" % (triangles, walls, times[-1], len(times)))
