"""Bad input, table-driven, for every Mesh2Fab filter.

Each case is a model (or a database) that a user could give. Each filter
either refuses it with an error message (and an empty output), or runs with a
documented fallback and warns; none crashes or hangs, no output array holds a
NaN where a number is due, and the input is left unchanged.
"""
import math
import os
import sys
import tempfile

import mesh2fab
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkIdTypeArray, vtkIntArray, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPartitionedDataSetCollection, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkLineSource


def box(x0, y0, z0, x1, y1, z1, part=None):
    cube = vtkCubeSource()
    cube.SetBounds(x0, x1, y0, y1, z0, z1)
    cube.Update()
    data = vtkPolyData()
    data.DeepCopy(cube.GetOutput())
    if part is not None:
        ids = vtkIdTypeArray()
        ids.SetName("PartId")
        ids.SetNumberOfValues(data.GetNumberOfCells())
        ids.Fill(part)
        data.GetCellData().AddArray(ids)
    return data


def append(*pieces):
    merge = vtkAppendPolyData()
    for piece in pieces:
        merge.AddInputData(piece)
    merge.Update()
    out = vtkPolyData()
    out.DeepCopy(merge.GetOutput())
    return out


def table(scale=1.0):
    s = scale
    legs = [box(x * s, y * s, 0, (x + 0.05) * s, (y + 0.05) * s, 0.7 * s, i)
            for i, (x, y) in enumerate([(-0.45, -0.25), (-0.45, 0.2), (0.4, -0.25), (0.4, 0.2)])]
    return append(*(legs + [box(-0.5 * s, -0.3 * s, 0.7 * s, 0.5 * s, 0.3 * s, 0.73 * s, 4)]))


def with_point(data, index, value):
    out = vtkPolyData()
    out.DeepCopy(data)
    double = vtkPoints()
    double.SetDataTypeToDouble()
    double.DeepCopy(out.GetPoints())  # keeps 1e200 a finite double
    out.SetPoints(double)
    p = list(out.GetPoint(index))
    p[0] = value
    out.GetPoints().SetPoint(index, p)
    return out


def with_part_ids(data, array):
    out = vtkPolyData()
    out.DeepCopy(data)
    out.GetCellData().RemoveArray("PartId")
    array.SetName("PartId")
    out.GetCellData().AddArray(array)
    return out


def empty():
    return vtkPolyData()


def points_only():
    data = vtkPolyData()
    points = vtkPoints()
    for i in range(5):
        points.InsertNextPoint(i, 0, 0)
    data.SetPoints(points)
    return data


def lines_only():
    line = vtkLineSource()
    line.Update()
    return line.GetOutput()


def float_part_ids():
    ids = vtkFloatArray()
    data = table()
    ids.SetNumberOfValues(data.GetNumberOfCells())
    for c in range(data.GetNumberOfCells()):
        ids.SetValue(c, 0.5 * c)
    return with_part_ids(data, ids)


def short_part_ids():
    ids = vtkIdTypeArray()
    ids.SetNumberOfValues(3)
    ids.Fill(0)
    return with_part_ids(table(), ids)


def tiny_parts(rows=50, columns=40):
    """2,000 small cubes on a grid, each close enough to touch its neighbours."""
    pieces = []
    for i in range(rows):
        for j in range(columns):
            pieces.append(box(i * 0.02, j * 0.02, 0, i * 0.02 + 0.01, j * 0.02 + 0.01, 0.01, len(pieces)))
    return append(*pieces)


def overlapping_parts():
    return append(*[box(0, 0, 0, 1, 1, 1, i) for i in range(4)])


def apart():
    return append(box(0, 0, 0, 1, 1, 1, 0), box(5, 0, 0, 6, 1, 1, 1), box(10, 0, 0, 11, 1, 1, 2))


def degenerate_and_duplicate():
    """The table with a zero-area triangle and a repeated one in leg 0."""
    data = table()
    out = vtkPolyData()
    out.DeepCopy(data)
    ids = out.GetCellData().GetArray("PartId")
    first = out.GetCell(0).GetPointIds()
    p0 = out.GetPoints().InsertNextPoint(0.0, 0.0, 0.0)
    p1 = out.GetPoints().InsertNextPoint(0.01, 0.0, 0.0)
    p2 = out.GetPoints().InsertNextPoint(0.02, 0.0, 0.0)
    polys = out.GetPolys()
    polys.InsertNextCell(3, (p0, p1, p2))
    polys.InsertNextCell(first.GetNumberOfIds(), [first.GetId(k) for k in range(first.GetNumberOfIds())])
    ids.InsertNextValue(0)
    ids.InsertNextValue(0)
    return out


def non_manifold():
    """A part of two boxes that share only an edge, beside a plain box."""
    return append(box(0, 0, 0, 1, 1, 1, 0), box(1, 1, 0, 2, 2, 1, 0), box(0, 0, 1, 1, 1, 2, 1))


def with_point_id(data, value):
    """`data` and one more triangle whose last corner is point `value`."""
    out = vtkPolyData()
    out.DeepCopy(data)
    out.GetPolys().InsertNextCell(3, [0, 1, value])
    return out


def contradictory_materials():
    data = table()
    materials = vtkIntArray()
    materials.SetName("PartMaterial")
    for value in (1, 2, 7, -3, 1):
        materials.InsertNextValue(value)
    data.GetFieldData().AddArray(materials)
    return data


# (name, input, what the part analysis must do: "error", or "ok" with or without a warning)
cases = [
    ("empty input", empty, "error"),
    ("points without cells", points_only, "error"),
    ("lines only", lines_only, "error"),
    ("NaN coordinate", lambda: with_point(table(), 3, float("nan")), "error"),
    ("infinite coordinate", lambda: with_point(table(), 3, float("inf")), "error"),
    # Squares of such coordinates overflow (the fuzz target found a crash there).
    ("coordinate beyond 1e100", lambda: with_point(table(), 3, 1e200), "error"),
    # Point ids beyond the points read memory that is not there (a crash, or a
    # length of 8e15 read from the heap).
    ("point id 300000000", lambda: with_point_id(table(), 300000000), "error"),
    ("negative point id", lambda: with_point_id(table(), -7), "error"),
    ("point id one past the last", lambda: with_point_id(table(), table().GetNumberOfPoints()), "error"),
    ("PartId of floats", float_part_ids, "error"),
    ("PartId of the wrong length", short_part_ids, "error"),
    ("contradictory material tags", contradictory_materials, "error"),
    ("quads (triangulated)", table, "ok"),
    ("degenerate and duplicate triangles", degenerate_and_duplicate, "ok"),
    ("non-manifold edges", non_manifold, "ok"),
    ("one part", lambda: box(0, 0, 0, 1, 1, 1, 0), "warn"),
    ("parts that touch nothing", apart, "warn"),
    ("parts that all overlap", overlapping_parts, "ok"),
    ("1e6-scale model", lambda: table(1e6), "ok"),
    ("1e-6-scale model", lambda: table(1e-6), "ok"),
    ("2000 tiny parts", tiny_parts, "ok"),
]

failures = []


def run(filter_, inputs, database=None):
    """Updates the filter; returns (errors, warnings)."""
    errors, warnings = [], []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        errors.append(message)

    @calldata_type(VTK_STRING)
    def on_warning(caller, event, message):
        warnings.append(message)

    filter_.AddObserver("ErrorEvent", on_error)
    filter_.AddObserver("WarningEvent", on_warning)
    filter_.GetExecutive().AddObserver("ErrorEvent", lambda *args: None)
    for port, data in enumerate(inputs):
        filter_.SetInputDataObject(port, data)
    if database is not None:
        filter_.SetInputDataObject(1, database)
    filter_.Update()
    return errors, warnings


def no_nan(data, name):
    fd = data.GetFieldData()
    for a in range(fd.GetNumberOfArrays()):
        array = fd.GetArray(a)
        if array is None or array.GetName() in ("ContactAngle", "ContactAngleBefore",
                                                 "BrokenContactAngle", "JointConfidence"):
            continue  # NaN means N/A there, by design
        for t in range(array.GetNumberOfTuples()):
            for c in range(array.GetNumberOfComponents()):
                if math.isnan(array.GetComponent(t, c)):
                    failures.append("%s: NaN in %s" % (name, array.GetName()))
                    return


def snapshot(data):
    points = data.GetPoints()
    corners = [repr(points.GetPoint(i)) for i in range(data.GetNumberOfPoints())] if points else []
    return (data.GetNumberOfPoints(), data.GetNumberOfCells(), data.GetFieldData().GetNumberOfArrays(),
            data.GetCellData().GetNumberOfArrays(), tuple(corners))


stages = [
    ("suggestion", mesh2fab.vtkMesh2FabMaterialSuggestion),
    ("angles", mesh2fab.vtkMesh2FabAngleOptimization),
    ("joints", mesh2fab.vtkMesh2FabJointInference),
    ("forming", mesh2fab.vtkMesh2FabJointForming),
    ("specification", mesh2fab.vtkMesh2FabFabricationSpecification),
]

for name, make, expected in cases:
    data = make()
    before = snapshot(data)
    analysis = mesh2fab.vtkMesh2FabPartAnalysis()
    errors, warnings = run(analysis, [data])
    if snapshot(data) != before:
        failures.append("%s: the input was changed" % name)
    if expected == "error":
        if not errors:
            failures.append("%s: no error from part analysis" % name)
        elif analysis.GetOutput().GetNumberOfCells() != 0:
            failures.append("%s: an error but a non-empty output" % name)
        # Every later stage refuses the raw input too.
        for stage, cls in stages:
            errors, _ = run(cls(), [data])
            if not errors:
                failures.append("%s: no error from %s" % (name, stage))
        print("%-32s refused: %s" % (name, errors[0][errors[0].find("): ") + 3:][:90] if errors else ""))
        continue
    if errors:
        failures.append("%s: part analysis failed: %s" % (name, errors))
        continue
    if expected == "warn" and not warnings:
        failures.append("%s: no warning from part analysis" % name)
    no_nan(analysis.GetOutput(), name + " (analysis)")
    # The analysed model through the later stages: each runs or refuses with a
    # message, and writes no NaN.
    upstream = analysis.GetOutput()
    outcome = []
    for stage, cls in stages:
        f = cls()
        errors, warnings = run(f, [upstream])
        outcome.append("%s %s" % (stage, "refused" if errors else ("warned" if warnings else "ok")))
        if not errors:
            out = f.GetOutputDataObject(0)
            if isinstance(out, vtkPolyData):
                no_nan(out, "%s (%s)" % (name, stage))
                upstream = out
    print("%-32s %s" % (name, ", ".join(outcome)))

# Databases: missing, empty, truncated, malformed.
work = tempfile.mkdtemp(prefix="mesh2fab-bad-")
truncated = os.path.join(work, "truncated.vtpc")
with open(truncated, "w") as f:
    f.write("<?xml version=\"1.0\"?>\n<VTKFile type=\"vtkPartitionedDataSetCollection\" version=\"1.0\">\n<vtkPartitioned")
empty_file = os.path.join(work, "empty.vtpc")
open(empty_file, "w").close()
not_xml = os.path.join(work, "not_xml.vtpc")
with open(not_xml, "w") as f:
    f.write("this is not a database\n")
analysed = mesh2fab.vtkMesh2FabPartAnalysis()
analysed.SetInputData(table())
analysed.Update()
for label, path in (("missing database", os.path.join(work, "nothing.vtpc")),
                    ("empty database file", empty_file),
                    ("truncated database file", truncated),
                    ("database that is not XML", not_xml)):
    reader = mesh2fab.vtkMesh2FabDatabaseReader()
    reader.SetFileName(path)
    errors, _ = run(reader, [])
    if not errors:
        failures.append("%s: the database reader did not refuse it" % label)
    print("%-32s refused: %s" % (label, errors[0][errors[0].find("): ") + 3:][:90] if errors else ""))
# A database with no model, and one whose model is not tagged.
untagged = vtkPartitionedDataSetCollection()
for stage, cls in stages[:3]:
    errors, _ = run(cls(), [analysed.GetOutput()], untagged)
    if not errors:
        failures.append("empty database collection: no error from %s" % stage)
# Unknown material names.
suggestion = mesh2fab.vtkMesh2FabMaterialSuggestion()
suggestion.SetFixedMaterials("part_0=plastic")
errors, _ = run(suggestion, [analysed.GetOutput()])
if not errors or "plastic" not in errors[0]:
    failures.append("unknown material name: %s" % errors)
reform = mesh2fab.vtkMesh2FabReform()
reform.SetPartTargets("no_such_part=wood")
errors, _ = run(reform, [analysed.GetOutput()])
if not errors or "no_such_part" not in errors[0]:
    failures.append("unknown part name: %s" % errors)
# The design check: an original without analysis, an empty stage output, a
# malformed stock table; the model against itself passes.
check = mesh2fab.vtkMesh2FabDesignCheck()
errors, _ = run(check, [analysed.GetOutput(), table()])
if not errors or "analysis" not in errors[0]:
    failures.append("design check, original not analysed: %s" % errors)
check = mesh2fab.vtkMesh2FabDesignCheck()
errors, _ = run(check, [empty(), analysed.GetOutput()])
if not errors:
    failures.append("design check, empty stage output: no error")
bad_stock = os.path.join(work, "stock.json")
with open(bad_stock, "w") as f:
    f.write('{"materials": {"wood": [{"form": "board", "thickness": [50, 3], "width": [1, 2]}]}}')
check = mesh2fab.vtkMesh2FabDesignCheck()
check.SetStockFile(bad_stock)
errors, _ = run(check, [analysed.GetOutput(), analysed.GetOutput()])
if not errors or "stock.json" not in errors[0]:
    failures.append("design check, malformed stock table: %s" % errors)
check = mesh2fab.vtkMesh2FabDesignCheck()
errors, warnings = run(check, [analysed.GetOutput(), analysed.GetOutput()])
if errors or not check.GetPassed():
    failures.append("design check of a model against itself: %s %s" % (errors, warnings))
# A file that does not exist, and one that is not a mesh.
reader = mesh2fab.vtkMesh2FabPartReader()
reader.SetFileName(os.path.join(work, "nothing.obj"))
errors, _ = run(reader, [])
if not errors:
    failures.append("missing model file: no error")
garbage = os.path.join(work, "garbage.ply")
with open(garbage, "wb") as f:
    f.write(b"\x00\x01garbage")
reader.SetFileName(garbage)
errors, _ = run(reader, [])
if not errors:
    failures.append("unreadable model file: no error")

for f in failures:
    print("FAIL", f)
print("bad input: %d cases, %d failures" % (len(cases) + 12, len(failures)))
sys.exit(1 if failures else 0)
