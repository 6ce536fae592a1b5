vtk_add_test_cxx(mesh2fabFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestMesh2FabAngleOptimization.cxx
  TestMesh2FabDatabase.cxx
  TestMesh2FabDesignCheck.cxx
  TestMesh2FabFabricationSpecification.cxx
  TestMesh2FabFabricationWriter.cxx
  TestMesh2FabJointForming.cxx
  TestMesh2FabMaterialSuggestion.cxx
  TestMesh2FabPartReader.cxx
  TestMesh2FabReform.cxx
  TestMesh2FabPartAnalysis.cxx
  TestMesh2FabWorkshopPlan.cxx)
vtk_test_cxx_executable(mesh2fabFiltersCxxTests tests)
