"""Mesh2Fab: reform multi-part furniture models for wood or metal fabrication.

The filters are VTK algorithms; they chain with any VTK pipeline::

    import mesh2fab
    reader = mesh2fab.vtkMesh2FabPartReader(FileName="chair/")
    analysis = mesh2fab.vtkMesh2FabPartAnalysis()
    analysis.SetInputConnection(reader.GetOutputPort())
    analysis.Update()
    model = analysis.GetOutput()        # the model, arrays in field data
    graph = analysis.GetOutputDataObject(1)  # contact and repetition graphs

`mesh2fab.part_table(model)` and `mesh2fab.contact_table(model)` return the
per-part and per-contact field arrays as lists of dictionaries.
"""

# The wrapped filters need VTK's Python modules loaded first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401

from .mesh2fabFilters import *  # noqa: F401,F403

MATERIALS = {0: "unknown", 1: "wood", 2: "metal"}
SHAPE_CLASSES = {0: "linear", 1: "curvilinear", 2: "planar", 3: "other"}


def _values(field_data, name, count):
    array = field_data.GetAbstractArray(name)
    if array is None or array.GetNumberOfTuples() != count:
        return None
    components = array.GetNumberOfComponents()
    if hasattr(array, "GetValue") and components == 1 and not hasattr(array, "GetTuple"):
        return [array.GetValue(i) for i in range(count)]
    if components == 1:
        return [array.GetTuple1(i) for i in range(count)]
    return [array.GetTuple(i) for i in range(count)]


def part_table(model):
    """The per-part field arrays of a Mesh2Fab model as a list of dicts."""
    fd = model.GetFieldData()
    names = fd.GetAbstractArray("PartName")
    count = names.GetNumberOfValues() if names is not None else 0
    columns = {}
    for name in ("PartName", "PartMaterial", "PartMaterialConfidence", "PartOBBCenter",
                 "PartOBBExtent", "PartArea", "PartAreaRatio", "PartThickness",
                 "PartShapeClass", "PartSourceModel", "PartSourcePart"):
        values = _values(fd, name, count)
        if values is not None:
            columns[name] = values
    rows = []
    for i in range(count):
        row = {key: values[i] for key, values in columns.items()}
        if "PartMaterial" in row:
            row["PartMaterial"] = MATERIALS.get(int(row["PartMaterial"]), "unknown")
        if "PartShapeClass" in row:
            row["PartShapeClass"] = SHAPE_CLASSES.get(int(row["PartShapeClass"]), "other")
        rows.append(row)
    return rows


def contact_table(model):
    """The per-contact field arrays of a Mesh2Fab model as a list of dicts."""
    fd = model.GetFieldData()
    pairs = fd.GetArray("ContactPair")
    count = pairs.GetNumberOfTuples() if pairs is not None else 0
    columns = {}
    for name in ("ContactPair", "ContactPoint", "ContactDistance", "ContactAngle",
                 "ContactAngleFeasibility", "ContactAngleBefore", "ContactIsNew",
                 "JointType", "JointTenonPart",
                 "JointMortisePart", "JointConfidence", "JointAmbiguous"):
        values = _values(fd, name, count)
        if values is not None:
            columns[name] = values
    rows = []
    for i in range(count):
        row = {key: values[i] for key, values in columns.items()}
        row["ContactPair"] = tuple(int(v) for v in row["ContactPair"])
        rows.append(row)
    return rows
