"""The ParaView plugin loads; its reader and analysis proxies run and give the arrays."""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import LoadPlugin

LoadPlugin(sys.argv[1], ns=globals())  # defines the Mesh2Fab proxies here
data = os.environ["MESH2FAB_DATA"]

folder = Mesh2FabPartFolderReader(FolderName=os.path.join(data, "ikea", "table_lack"))
analysis = Mesh2FabPartAnalysis(Input=folder)
analysis.ContactDistance = 0.01
analysis.ThicknessSamples = 500
analysis.RepetitionTolerance = 0.005
analysis.MirroredRepetitions = 1
analysis.ElongationRatio = 3.0
analysis.AngleNeighborhood = 0.05
analysis.ThicknessBinWidth = 0.001
analysis.Seed = 7
analysis.UpdatePipeline()
model = sm.Fetch(analysis)
fd = model.GetFieldData()
names = fd.GetAbstractArray("PartName")
assert names.GetNumberOfValues() == 6, names.GetNumberOfValues()
assert [names.GetValue(i) for i in range(6)] == ["00", "01", "02", "03", "04", "05"]
# LACK: a top and a shelf on four legs; every leg touches both.
pairs = fd.GetArray("ContactPair")
edges = sorted(tuple(int(v) for v in pairs.GetTuple2(i)) for i in range(pairs.GetNumberOfTuples()))
assert edges == [(0, 2), (0, 3), (0, 4), (0, 5), (1, 2), (1, 3), (1, 4), (1, 5)], edges
assert fd.GetArray("RepetitionPair").GetNumberOfTuples() == 6
graph = sm.Fetch(analysis, idx=1)
assert graph.GetNumberOfLines() == 8 + 6, graph.GetNumberOfLines()

# A folder with a tag sidecar is read tagged; ReadTags off ignores it.
import json
import shutil
import tempfile
tagged_folder = os.path.join(tempfile.mkdtemp(), "lack")
shutil.copytree(os.path.join(data, "ikea", "table_lack"), tagged_folder)
with open(os.path.join(tagged_folder, "mesh2fab-tags.json"), "w") as f:
    json.dump({"category": "table",
               "materials": {"00": "wood", "01": "wood", "02": "metal", "03": "metal", "04": "metal",
                             "05": "metal"},
               "joints": [{"parts": ["00", "02"], "type": "screw"}]}, f)
tagged = Mesh2FabPartFolderReader(FolderName=tagged_folder)
tagged.UpdatePipeline()
tagged_fd = sm.Fetch(tagged).GetFieldData()
assert [int(tagged_fd.GetArray("PartMaterial").GetValue(p)) for p in range(6)] == [1, 1, 2, 2, 2, 2]
joint_types = tagged_fd.GetAbstractArray("JointType")
assert sorted(joint_types.GetValue(c) for c in range(joint_types.GetNumberOfValues()) if joint_types.GetValue(c)) == ["screw"]
tagged.ReadTags = 0
tagged.UpdatePipeline()
assert all(int(sm.Fetch(tagged).GetFieldData().GetArray("PartMaterial").GetValue(p)) == 0 for p in range(6))

# The file reader splits a one-group OBJ by connectivity.
reader = Mesh2FabPartReader(FileName=os.path.join(data, "ikea", "table_lack", "02.obj"))
reader.SplitByConnectivity = 0
reader.UpdatePipeline()
single = sm.Fetch(reader)
assert single.GetFieldData().GetAbstractArray("PartName").GetValue(0) == "model.001_model.085"
print("plugin ok:", len(edges), "contacts")

# The furniture source, every property set, and the default database.
source = Mesh2FabFurniture()
source.Category = "Bed"
source.Style = "Metal"
source.Seed = 4
source.TubeSegments = 12
source.UpdatePipeline()
bed = sm.Fetch(source)
assert bed.GetFieldData().GetAbstractArray("ModelCategory").GetValue(0) == "bed"
joints = bed.GetFieldData().GetAbstractArray("JointType")
assert joints.GetNumberOfValues() == bed.GetFieldData().GetArray("ContactPair").GetNumberOfTuples() > 10
database = Mesh2FabDatabase()
database.FileName = ""
database.UpdatePipeline()
info = database.GetDataInformation().DataInformation
assert info.GetNumberOfDataSets() == 152, info.GetNumberOfDataSets()
assert info.GetDataSetTypeAsString() == "vtkPartitionedDataSetCollection" or info.GetCompositeDataSetType() > 0
suggestion = Mesh2FabMaterialSuggestion(Input=source, Database=database)
suggestion.Alpha = 0.1
suggestion.Beta = 20.0
suggestion.SigmaObb = 0.1
suggestion.SigmaAreaRatio = 0.1
suggestion.SigmaThickness = 0.02
suggestion.SigmaDistance = 0.2
suggestion.SigmaAngle = 10.0
suggestion.UseContactTerm = 1
suggestion.UseAngleTerm = 1
suggestion.FixedMaterials = "0=metal"
suggestion.UseInputMaterials = 0
suggestion.MaxIterations = 100
suggestion.Damping = 0.5
suggestion.MaxProduct = 0
suggestion.CacheDirectory = ""
suggestion.UpdatePipeline()
suggested = sm.Fetch(suggestion)
materials = suggested.GetFieldData().GetArray("PartMaterial")
assert materials.GetValue(0) == 2
assert all(materials.GetValue(i) in (1, 2) for i in range(materials.GetNumberOfTuples()))
reform = Mesh2FabReform(Input=suggestion, Database=database)
reform.Target = "Flip"
reform.PartTargets = "0=wood"
reform.UseAllParts = 0
reform.Compact = 0
reform.SubsetSize = 0
reform.SubsetSeed = 0
reform.Categories = ""
reform.Alpha = 0.1
reform.Beta = 20.0
reform.SigmaObb = 0.1
reform.SigmaAreaRatio = 0.1
reform.RestoreIterations = 5
reform.StretchToContacts = 1
reform.MaxIterations = 200
reform.Damping = 0.5
reform.Fit = "Design"
reform.MillimetresPerUnit = 0.0
reform.SplitMembers = 1
reform.StockFile = ""
reform.CacheDirectory = ""
reform.UpdatePipeline()
reformed = sm.Fetch(reform)
materials = reformed.GetFieldData().GetArray("PartMaterial")
assert materials.GetValue(0) == 1
assert reformed.GetFieldData().GetArray("PartSourceModel").GetRange()[0] >= 0
angles = Mesh2FabAngleOptimization(Input=reform, Database=database)
angles.FeasibilityThreshold = 0.2
angles.UpAxis = "+Z"
angles.MaxAssignments = 512
angles.LengthWeight = 1.0
angles.RepulsionWeight = 0.1
angles.RepulsionSigma = 0.05
angles.FixGrounded = 1
angles.CacheDirectory = ""
angles.UpdatePipeline()
optimized = sm.Fetch(angles)
feasibility = optimized.GetFieldData().GetArray("ContactAngleFeasibility")
assert feasibility is not None
assert feasibility.GetNumberOfTuples() == optimized.GetFieldData().GetArray("ContactPair").GetNumberOfTuples()
assert tuple(optimized.GetFieldData().GetArray("ModelUpAxis").GetTuple3(0)) == (0.0, 0.0, 1.0)
graph = sm.Fetch(angles, idx=1)
assert graph.GetCellData().GetArray("ContactAngleFeasibility") is not None
joints = Mesh2FabJointInference(Input=angles, Database=database)
joints.Neighbours = 5
joints.AmbiguityRatio = 0.6
joints.SigmaObb = 0.1
joints.SigmaDistance = 0.2
joints.SigmaAxisAngles = 360.0
joints.CacheDirectory = ""
joints.UpdatePipeline()
jointed = sm.Fetch(joints)
types = jointed.GetFieldData().GetAbstractArray("JointType")
assert types.GetNumberOfValues() == jointed.GetFieldData().GetArray("ContactPair").GetNumberOfTuples() > 0
assert jointed.GetFieldData().GetArray("JointTenonPart") is not None
forming = Mesh2FabJointForming(Input=joints)
forming.Clearance = 0.2
forming.MillimetresPerUnit = 1000.0
forming.TenonThicknessFraction = 1.0 / 3.0
forming.TenonWidthFraction = 2.0 / 3.0
forming.TenonDepthFraction = 2.0 / 3.0
forming.RefineParts = 1
forming.WallFraction = 0.1
forming.TrimOverlaps = 1
forming.UpdatePipeline()
formed = sm.Fetch(forming)
formed_parts = formed.GetFieldData().GetAbstractArray("PartName").GetNumberOfTuples()
part_formed = formed.GetFieldData().GetArray("PartFormed")
assert part_formed is not None and part_formed.GetNumberOfTuples() == formed_parts
# Parts the forming added (dowels) follow the model's own.
original = jointed.GetFieldData().GetAbstractArray("PartName").GetNumberOfTuples()
assert all(part_formed.GetValue(p) == 2 for p in range(original, formed_parts))
assert all(part_formed.GetValue(p) in (0, 1) for p in range(original))
# Every contact says how it was joined, or why not.
status = formed.GetFieldData().GetAbstractArray("JointStatus")
contacts = formed.GetFieldData().GetArray("ContactPair").GetNumberOfTuples()
assert status is not None and status.GetNumberOfValues() == contacts
assert all(status.GetValue(c) in ("cut", "marked", "fitted", "rests", "not formed", "none") for c in range(contacts))
assert formed.GetFieldData().GetAbstractArray("JointNote").GetNumberOfValues() == contacts
markers = sm.Fetch(forming, idx=2)
assert markers.GetCellData().GetArray("MarkerContact").GetNumberOfTuples() == markers.GetNumberOfCells()
spec = Mesh2FabFabricationSpecification(Input=forming)
spec.MillimetresPerUnit = 1000.0
spec.TenonThicknessFraction = 1.0 / 3.0
spec.TenonWidthFraction = 2.0 / 3.0
spec.TenonDepthFraction = 2.0 / 3.0
spec.UpdatePipeline()
cuts = sm.Fetch(spec)
joint_list = sm.Fetch(spec, idx=1)
assert cuts.GetNumberOfRows() > 0
assert sum(cuts.GetValueByName(r, "Count").ToInt() for r in range(cuts.GetNumberOfRows())) == formed_parts
assert joint_list.GetNumberOfRows() == jointed.GetFieldData().GetArray("ContactPair").GetNumberOfTuples()
assert joint_list.GetColumnByName("Status") is not None and joint_list.GetColumnByName("Note") is not None
# The workshop plan: every part planned is laid out on a sheet or a length,
# what to buy priced, and the model's stability figured.
workshop = Mesh2FabWorkshopPlan(Input=forming)
workshop.CatalogueFile = ""
workshop.MillimetresPerUnit = 0.0
workshop.MinimumTippingAngle = 10.0
workshop.SitterForce = 1000.0
workshop.TopEdgeForce = 500.0
workshop.UpdatePipeline()
layout = sm.Fetch(workshop)
purchases = sm.Fetch(workshop, idx=1)
planned = sm.Fetch(workshop, idx=2)
stability = sm.Fetch(workshop, idx=3)
assert purchases.GetNumberOfRows() > 0
assert all(purchases.GetValueByName(r, "Count").ToInt() >= 1 for r in range(purchases.GetNumberOfRows()))
assert planned.GetNumberOfRows() == formed_parts
laid_out = {int(layout.GetCellData().GetArray("PartId").GetValue(c)) for c in range(layout.GetNumberOfCells())}
for r in range(planned.GetNumberOfRows()):
    if planned.GetValueByName(r, "Kind").ToString() in ("sheet", "length") and not planned.GetValueByName(r, "Oversize").ToInt():
        assert r in laid_out, r
assert stability.GetNumberOfRows() >= 1
assert stability.GetFieldData().GetArray("TippingAngle").GetValue(0) > 0.0
assembly = sm.Fetch(workshop, idx=4)
assert assembly.GetNumberOfRows() == formed_parts
assert assembly.GetValueByName(0, "Direction").ToString() == "base"
exploded = sm.Fetch(workshop, idx=5)
assert exploded.GetNumberOfCells() == formed.GetNumberOfCells()
check = Mesh2FabDesignCheck(Input=forming, Original=source)
check.HD95Limit = 0.05
check.BoxTolerance = 0.1
check.FloorTolerance = 0.01
check.InterferenceLimit = 0.005
check.Interference = 1
check.Samples = 2000
check.MillimetresPerUnit = 0.0
check.StockFile = ""
check.UpdatePipeline()
checked = sm.Fetch(check)
names = checked.GetFieldData().GetAbstractArray("DesignChecks")
assert [names.GetValue(k) for k in range(names.GetNumberOfValues())] == [
    "shape", "box", "floor", "floating", "interference", "collision", "closed", "stock"]
assert checked.GetFieldData().GetArray("DesignHD95").GetValue(0) >= 0.0
assert checked.GetFieldData().GetArray("PartSectionMm").GetNumberOfTuples() == formed_parts
# Coloured by material or joint type, the colour maps are categorical, each
# value named in the legend (the plugin's settings), unless the user says
# otherwise; other arrays keep ParaView's default.
from paraview.simple import ColorBy, GetColorTransferFunction, Show
ColorBy(Show(forming), ("CELLS", "Material"))
material_map = GetColorTransferFunction("Material")
assert material_map.InterpretValuesAsCategories == 1
assert list(material_map.Annotations) == ["0", "unknown", "1", "wood", "2", "metal"]
assert len(material_map.IndexedColors) == 9
joint_map = GetColorTransferFunction("JointType")
assert joint_map.InterpretValuesAsCategories == 1
assert list(joint_map.Annotations)[0::2][:3] == ["mortise_and_tenon", "dowel", "dovetail"]
assert GetColorTransferFunction("ContactAngle").InterpretValuesAsCategories == 0

# File > Save Data on the formed model: the fabrication package, a folder, in
# millimetres; saved again in model units over it, with Overwrite.
import json
import os
import tempfile
from paraview.simple import SaveData
package = os.path.join(tempfile.mkdtemp(), "chair.m2fab")
SaveData(package, proxy=forming)
contents = json.load(open(os.path.join(package, "package.json")))
assert contents["unit"] == "mm" and len(contents["parts"]) == formed_parts, contents
assert contents["workshop"]["mass_kg"] > 0.0 and "tipping_angle" in contents["workshop"]["stability"]
assert os.path.isfile(os.path.join(package, "workshop", "cutting.svg"))
assert len(os.listdir(os.path.join(package, "parts"))) == formed_parts
with open(os.path.join(package, "model.obj")) as f:
    assert "lengths in millimetres" in f.readline()
SaveData(package, proxy=forming, LengthUnit="Model units", Overwrite=1)
assert json.load(open(os.path.join(package, "package.json")))["unit"] == "model"
print("furniture source, database, material suggestion, reform, angles, joints, forming, "
      "specification, workshop plan, design check and fabrication package ok")
