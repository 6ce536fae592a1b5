# The VTK layer: thin filters that convert between vtkPolyData and the core
# model (vtkMesh2FabModel), map properties to options, report progress and
# errors. No algorithm lives here.
set(classes
  vtkMesh2FabAngleOptimization
  vtkMesh2FabDatabaseReader
  vtkMesh2FabDatabaseStage
  vtkMesh2FabDesignCheck
  vtkMesh2FabFabricationSpecification
  vtkMesh2FabFabricationWriter
  vtkMesh2FabFurnitureSource
  vtkMesh2FabJointForming
  vtkMesh2FabJointInference
  vtkMesh2FabMaterialSuggestion
  vtkMesh2FabPartAnalysis
  vtkMesh2FabPartReader
  vtkMesh2FabReform
  vtkMesh2FabWorkshopPlan)

vtk_module_add_module(Mesh2Fab::Filters
  CLASSES ${classes}
  HEADERS vtkMesh2FabArrayNames.h vtkMesh2FabPackage.h
  SOURCES vtkMesh2FabModel.cxx vtkMesh2FabDatabase.cxx vtkMesh2FabStage.cxx vtkMesh2FabPackage.cxx
    vtkMesh2FabWorkshop.cxx
  PRIVATE_HEADERS vtkMesh2FabModel.h vtkMesh2FabDatabase.h vtkMesh2FabStage.h vtkMesh2FabWorkshop.h)
vtk_module_link(Mesh2Fab::Filters PRIVATE Mesh2Fab::Core nlohmann_json::nlohmann_json)
vtk_module_compile_options(Mesh2Fab::Filters PRIVATE ${MESH2FAB_WARNING_FLAGS})

# Where the build generates the default database (Apps/mesh2fab), so that the
# filters find it in the build tree too.
set(MESH2FAB_BUILD_DATABASE "${CMAKE_BINARY_DIR}/share/mesh2fab/database.vtpc" CACHE INTERNAL "")
vtk_module_definitions(Mesh2Fab::Filters PRIVATE "MESH2FAB_BUILD_DATABASE=\"${MESH2FAB_BUILD_DATABASE}\"")
vtk_module_link(Mesh2Fab::Filters PRIVATE ${CMAKE_DL_LIBS})
