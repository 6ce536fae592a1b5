# The VTK layer: thin filters that convert between vtkPolyData and the core
# model (vtkMesh2FabModel), map properties to options, report progress and
# errors. No algorithm lives here.
set(classes
  vtkMesh2FabFurnitureSource
  vtkMesh2FabPartAnalysis
  vtkMesh2FabPartReader)

vtk_module_add_module(Mesh2Fab::Filters
  CLASSES ${classes}
  HEADERS vtkMesh2FabArrayNames.h
  SOURCES vtkMesh2FabModel.cxx
  PRIVATE_HEADERS vtkMesh2FabModel.h)
vtk_module_link(Mesh2Fab::Filters PRIVATE Mesh2Fab::Core)
vtk_module_compile_options(Mesh2Fab::Filters PRIVATE ${MESH2FAB_WARNING_FLAGS})
