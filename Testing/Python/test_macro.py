"""The bundled ParaView macro builds the whole pipeline on a bundled model.

    pvpython test_macro.py PLUGIN MACRO MODEL
"""
import os
import sys

from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403

plugin, macro, model = sys.argv[1:4]
LoadPlugin(plugin, remote=False, ns=globals())
os.environ["MESH2FAB_MODEL"] = model
os.environ["MESH2FAB_TARGET"] = "metal"
exec(compile(open(macro).read(), macro, "exec"), globals())

for name in ("Model", "Part Analysis", "Material Suggestion", "Reform", "Angle Optimization",
             "Joint Inference", "Joint Forming", "Fabrication Specification"):
    assert FindSource(name) is not None, "the macro made no %r" % name
formed = sm.Fetch(FindSource("Joint Forming"))
materials = formed.GetFieldData().GetArray("PartMaterial")
assert materials.GetNumberOfTuples() > 0
assert all(materials.GetValue(i) == 2 for i in range(materials.GetNumberOfTuples())), "not all metal"
cuts = sm.Fetch(FindSource("Fabrication Specification"))
count = sum(cuts.GetValueByName(r, "Count").ToInt() for r in range(cuts.GetNumberOfRows()))
assert count == materials.GetNumberOfTuples(), "the cut list counts %d parts" % count
assert len(GetViews()) >= 2, "the macro opened no spreadsheet view"
print("macro ok: %d parts, %d cut list rows" % (count, cuts.GetNumberOfRows()))
