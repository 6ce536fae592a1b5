find_package(GTest REQUIRED)
add_executable(Mesh2FabCoreTests
  TestAngleOptimization.cxx
  TestAssembly.cxx
  TestBeliefPropagation.cxx
  TestDesignCheck.cxx
  TestFabrication.cxx
  TestFurniture.cxx
  TestJointForming.cxx
  TestJointInference.cxx
  TestMaterialSuggestion.cxx
  TestOrientedBox.cxx
  TestOutline.cxx
  TestPartAnalysis.cxx
  TestPartRefinement.cxx
  TestReform.cxx
  TestShapes.cxx
  TestStagedFolder.cxx
  TestTagFile.cxx
  TestTraining.cxx
  TestWorkshop.cxx
  TestShapes.h)
# The models built for the benchmarks serve the tests too.
target_link_libraries(Mesh2FabCoreTests PRIVATE Mesh2Fab::Core Mesh2FabBenchmarkModels GTest::gtest GTest::gtest_main)
target_compile_options(Mesh2FabCoreTests PRIVATE ${MESH2FAB_WARNING_FLAGS})
gtest_discover_tests(Mesh2FabCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
# The catalogue test reads Data/workshop.json from the source tree.
target_compile_definitions(Mesh2FabCoreTests PRIVATE "MESH2FAB_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
