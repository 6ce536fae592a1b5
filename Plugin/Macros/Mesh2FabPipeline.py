"""Mesh2Fab: the whole pipeline, as a ParaView macro.

Macros > Import new macro... and pick this file (with the Mesh2Fab plugin
loaded). It reads the model named by the MESH2FAB_MODEL environment variable
(an OBJ, a folder of part files, PLY, STL or VTP), or makes a metal chair with
the furniture source when it is not set, then runs every stage: part analysis,
material suggestion, reform to MESH2FAB_TARGET (wood, metal or flip; default
wood), angle optimization, joint inference, joint forming and the fabrication
specification. The reformed model shows coloured by material with its joint
graph coloured by joint type, and the cut list opens in a spreadsheet view.
"""
import os

from paraview.simple import *  # noqa: F401,F403

path = os.environ.get("MESH2FAB_MODEL", "")
target = {"wood": "To wood", "metal": "To metal", "flip": "Flip"}[os.environ.get("MESH2FAB_TARGET", "wood")]
if path:
    source = Mesh2FabPartReader(registrationName="Model", FileName=path)
    analysis = Mesh2FabPartAnalysis(registrationName="Part Analysis", Input=source)
else:
    source = Mesh2FabFurniture(registrationName="Model")
    source.Category = "Chair"
    source.Style = "Metal"
    analysis = source
suggestion = Mesh2FabMaterialSuggestion(registrationName="Material Suggestion", Input=analysis)
suggestion.UseInputMaterials = 1
reform = Mesh2FabReform(registrationName="Reform", Input=suggestion)
reform.Target = target
angles = Mesh2FabAngleOptimization(registrationName="Angle Optimization", Input=reform)
joints = Mesh2FabJointInference(registrationName="Joint Inference", Input=angles)
forming = Mesh2FabJointForming(registrationName="Joint Forming", Input=joints)
specification = Mesh2FabFabricationSpecification(registrationName="Fabrication Specification", Input=forming)

view = GetActiveViewOrCreate("RenderView")
model = Show(OutputPort(forming, 0), view)
ColorBy(model, ("CELLS", "Material"))  # categorical: the plugin's colour maps
model.SetScalarBarVisibility(view, True)
graph = Show(OutputPort(forming, 1), view)
ColorBy(graph, ("CELLS", "JointType"))
graph.LineWidth = 3.0
markers = Show(OutputPort(forming, 2), view)  # weld seams, bolt and screw axes
markers.ColorArrayName = ["POINTS", ""]
markers.AmbientColor = markers.DiffuseColor = [0.85, 0.1, 0.1]
markers.LineWidth = 4.0
view.ResetCamera()
Render(view)

layout = GetLayout(view)
layout.SplitHorizontal(0, 0.6)
sheet = CreateView("SpreadSheetView")
AssignViewToLayout(view=sheet, layout=layout, hint=2)
Show(OutputPort(specification, 0), sheet)
Render(sheet)
