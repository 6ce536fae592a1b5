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


def design_checks(model):
    """The design check's figures of a model (the output of
    vtkMesh2FabDesignCheck) as a dict: hd95, box_ratio, floor_depth,
    floating_parts, max_interference, open_parts, off_stock_parts, and
    passed (check name to bool) and all_passed; None when the model was not
    checked."""
    fd = model.GetFieldData()
    if fd.GetArray("DesignHD95") is None:
        return None

    def scalar(name):
        return fd.GetArray(name).GetValue(0)

    names = fd.GetAbstractArray("DesignChecks")
    passed = fd.GetArray("DesignCheckPassed")
    return {
        "hd95": scalar("DesignHD95"),
        "box_ratio": fd.GetArray("DesignBoxRatio").GetTuple3(0),
        "floor_depth": scalar("DesignFloorDepth"),
        "floating_parts": int(scalar("DesignFloatingParts")),
        "input_floating_parts": int(scalar("DesignInputFloatingParts")),
        "max_interference": scalar("DesignMaxInterference"),
        "open_parts": int(scalar("DesignOpenParts")),
        "off_stock_parts": int(scalar("DesignOffStockParts")),
        "passed": {names.GetValue(k): bool(passed.GetValue(k)) for k in range(names.GetNumberOfValues())},
        "all_passed": bool(fd.GetArray("DesignPassed").GetValue(0)),
    }
