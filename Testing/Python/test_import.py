"""`import mesh2fab` works and its filters run: the five-box table has four contacts."""
import sys

import mesh2fab
from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource


def box(bounds, part):
    cube = vtkCubeSource()
    cube.SetBounds(*bounds)
    cube.Update()
    mesh = cube.GetOutput()
    ids = vtkIdTypeArray()
    ids.SetName("PartId")
    ids.SetNumberOfValues(mesh.GetNumberOfCells())
    ids.Fill(part)
    mesh.GetCellData().AddArray(ids)
    return mesh


append = vtkAppendPolyData()
part = 0
for x in (-0.425, 0.425):
    for y in (-0.225, 0.225):
        append.AddInputData(box((x - 0.025, x + 0.025, y - 0.025, y + 0.025, 0.0, 0.7), part))
        part += 1
append.AddInputData(box((-0.5, 0.5, -0.3, 0.3, 0.7, 0.73), 4))

analysis = mesh2fab.vtkMesh2FabPartAnalysis()
analysis.SetInputConnection(append.GetOutputPort())
analysis.Update()
contacts = mesh2fab.contact_table(analysis.GetOutput())
parts = mesh2fab.part_table(analysis.GetOutput())
pairs = sorted(c["ContactPair"] for c in contacts)
assert pairs == [(0, 4), (1, 4), (2, 4), (3, 4)], pairs
assert [p["PartShapeClass"] for p in parts] == ["linear"] * 4 + ["planar"], parts
assert abs(parts[4]["PartThickness"] - 0.03) < 0.0006, parts[4]
graph = analysis.GetOutputDataObject(1)
assert graph.GetNumberOfLines() == 10, graph.GetNumberOfLines()
print("mesh2fab imported from", mesh2fab.__file__, "with", sys.executable)
