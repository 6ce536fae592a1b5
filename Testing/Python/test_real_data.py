"""Part analysis, material suggestion and reform on real IKEA models (CC-BY-4.0, see Data/ikea/README.md).

Every model: one part per file, every part with a positive thickness or a
warning that names it (open flat sheets), and a connected contact graph.
The three bundled models always run; six more from the shared data set when it
is present.
"""
import glob
import os
import sys

import mesh2fab
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING

bundled = os.path.join(os.environ["MESH2FAB_DATA"], "ikea")
shared = os.environ.get("MESH2FAB_SHARED_DATA", "")
folders = [os.path.join(bundled, m) for m in ("table_lack", "chair_stefan", "chair_skogsta_2")]
extra = ["Chair/perjohan", "Table/klingsbo_1", "Bench/applaro_3", "Shelf/laiva", "Desk/alex",
         "Misc/satsumas"]
if os.path.isdir(shared):
    folders += [os.path.join(shared, m) for m in extra]
else:
    print("shared IKEA set not found at %r: testing the bundled models only" % shared)


def components(count, pairs):
    parent = list(range(count))

    def find(x):
        while parent[x] != x:
            x = parent[x]
        return x

    for a, b in pairs:
        parent[find(a)] = find(b)
    return len({find(i) for i in range(count)})


failures = []
for folder in folders:
    warnings = []

    @calldata_type(VTK_STRING)
    def on_warning(caller, event, message, warnings=warnings):
        warnings.append(message)

    @calldata_type(VTK_STRING)
    def on_error(caller, event, message):
        failures.append("%s: error %s" % (folder, message))

    reader = mesh2fab.vtkMesh2FabPartReader()
    reader.SetFileName(folder)
    reader.AddObserver("ErrorEvent", on_error)
    analysis = mesh2fab.vtkMesh2FabPartAnalysis()
    analysis.SetInputConnection(reader.GetOutputPort())
    analysis.AddObserver("WarningEvent", on_warning)
    analysis.AddObserver("ErrorEvent", on_error)
    analysis.Update()
    model = analysis.GetOutput()
    parts = mesh2fab.part_table(model)
    contacts = mesh2fab.contact_table(model)
    files = sorted(os.path.splitext(os.path.basename(f))[0] for f in glob.glob(folder + "/*.obj"))
    if [p["PartName"] for p in parts] != files:
        failures.append("%s: parts %s are not the files %s" % (folder, [p["PartName"] for p in parts], files))
    for p in parts:
        if not p["PartThickness"] > 0 and not any("'%s'" % p["PartName"] in w for w in warnings):
            failures.append("%s: part %s has thickness %r and no warning" % (folder, p["PartName"], p["PartThickness"]))
        extent = p["PartOBBExtent"]
        if not (extent[0] >= extent[1] >= extent[2] >= 0):
            failures.append("%s: part %s has unsorted extents %s" % (folder, p["PartName"], extent))
    # Material suggestion against the default database: every part wood or metal.
    suggestion = mesh2fab.vtkMesh2FabMaterialSuggestion()
    suggestion.SetInputConnection(analysis.GetOutputPort())
    suggestion.AddObserver("ErrorEvent", on_error)
    suggestion.Update()
    suggested = mesh2fab.part_table(suggestion.GetOutput())
    for p in suggested:
        if p["PartMaterial"] not in ("wood", "metal") or not 0.5 <= p["PartMaterialConfidence"] <= 1.0:
            failures.append("%s: part %s suggested %s with confidence %r" % (
                folder, p["PartName"], p["PartMaterial"], p["PartMaterialConfidence"]))
    # Reform to wood and to metal: every part replaced, of the target material.
    reformed_to = {}
    for target, code in (("wood", 1), ("metal", 2)):
        reform = mesh2fab.vtkMesh2FabReform()
        reform.SetInputConnection(suggestion.GetOutputPort())
        reform.SetTarget(code)
        reform.AddObserver("ErrorEvent", on_error)
        reform.Update()
        reformed = mesh2fab.part_table(reform.GetOutput())
        # Every part reformed, or split into members named part.1, part.2, ...
        names = {p["PartName"] for p in parts}
        if any(p["PartMaterial"] != target for p in reformed) or any(
                r["PartName"] not in names and r["PartName"].rsplit(".", 1)[0] not in names for r in reformed) or len(
                reformed) < len(parts):
            failures.append("%s: reform to %s gave %s" % (folder, target, [
                (p.get("PartName"), p.get("PartMaterial")) for p in reformed]))
        if any(p.get("PartSourceModel", -1) < 0 for p in reformed):
            failures.append("%s: reform to %s left a part without a source" % (folder, target))
        reformed_to[target] = len(mesh2fab.contact_table(reform.GetOutput()))
        # Angle optimization: every contact judged, none made worse, the model
        # still one connected piece (OBJ input is +Y up).
        angles = mesh2fab.vtkMesh2FabAngleOptimization()
        angles.SetInputConnection(reform.GetOutputPort())
        angles.AddObserver("ErrorEvent", on_error)
        angles.Update()
        optimized = angles.GetOutput()
        after = mesh2fab.contact_table(optimized)
        if any(not 0.0 <= c.get("ContactAngleFeasibility", -1) <= 1.0 for c in after):
            failures.append("%s: a contact without feasibility after the angle stage (%s)" % (folder, target))
        if angles.GetInfeasibleAfter() > angles.GetInfeasibleBefore():
            failures.append("%s: the angle stage made %d infeasible contacts of %d (%s)" % (
                folder, angles.GetInfeasibleAfter(), angles.GetInfeasibleBefore(), target))
        up = optimized.GetFieldData().GetArray("ModelUpAxis")
        if up is None or tuple(up.GetTuple3(0)) != (0.0, 1.0, 0.0):
            failures.append("%s: the angle stage did not take +Y up" % folder)
        if components(len(reformed), [c["ContactPair"] for c in after]) > components(
                len(reformed), [c["ContactPair"] for c in mesh2fab.contact_table(reform.GetOutput())]):
            failures.append("%s: the angle stage split the model (%s)" % (folder, target))
        # Joints for the reformed model: one per contact, of the vocabulary.
        joints = mesh2fab.vtkMesh2FabJointInference()
        joints.SetInputConnection(angles.GetOutputPort())
        joints.AddObserver("ErrorEvent", on_error)
        joints.Update()
        inferred = mesh2fab.contact_table(joints.GetOutput())
        if any(not c.get("JointType") for c in inferred):
            failures.append("%s: a contact without a joint after reform to %s" % (folder, target))
    count = components(len(parts), [c["ContactPair"] for c in contacts])
    if count != 1:
        failures.append("%s: the contact graph has %d components" % (folder, count))
    for c in contacts:
        angle = c["ContactAngle"]
        if angle == angle and not 0.0 <= angle <= 90.0:
            failures.append("%s: contact angle %r out of [0, 90]" % (folder, angle))
    print("%-40s %2d parts %3d contacts %d warnings, suggested %s, reformed contacts wood %d metal %d" % (
        os.path.relpath(folder, os.path.dirname(folder) + "/.."), len(parts), len(contacts), len(warnings),
        "".join(p["PartMaterial"][0] for p in suggested), reformed_to["wood"], reformed_to["metal"]))

for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
