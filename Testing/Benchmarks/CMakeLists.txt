# Benchmarks print figures; they are built with the project and run by hand
# (a quick smoke run is a test, with no timing asserted).
add_library(Mesh2FabBenchmarkModels STATIC BenchmarkModels.cxx BenchmarkModels.h)
target_include_directories(Mesh2FabBenchmarkModels PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(Mesh2FabBenchmarkModels PUBLIC Mesh2Fab::Core)

add_executable(BenchmarkPartAnalysis BenchmarkPartAnalysis.cxx)
target_link_libraries(BenchmarkPartAnalysis PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkPartAnalysis PRIVATE ${MESH2FAB_WARNING_FLAGS})
add_test(NAME Mesh2Fab.Benchmark.PartAnalysisRuns COMMAND BenchmarkPartAnalysis --quick)

add_executable(BenchmarkDatabase BenchmarkDatabase.cxx)
target_link_libraries(BenchmarkDatabase PRIVATE Mesh2Fab::Core)
target_compile_options(BenchmarkDatabase PRIVATE ${MESH2FAB_WARNING_FLAGS})

add_executable(BenchmarkMaterialSuggestion BenchmarkMaterialSuggestion.cxx)
target_link_libraries(BenchmarkMaterialSuggestion PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkMaterialSuggestion PRIVATE ${MESH2FAB_WARNING_FLAGS})
add_test(NAME Mesh2Fab.Benchmark.MaterialSuggestionRuns COMMAND BenchmarkMaterialSuggestion --quick)

add_executable(BenchmarkReform BenchmarkReform.cxx)
target_link_libraries(BenchmarkReform PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkReform PRIVATE ${MESH2FAB_WARNING_FLAGS})
add_test(NAME Mesh2Fab.Benchmark.ReformRuns COMMAND BenchmarkReform 1)

add_executable(BenchmarkJointInference BenchmarkJointInference.cxx)
target_link_libraries(BenchmarkJointInference PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkJointInference PRIVATE ${MESH2FAB_WARNING_FLAGS})
add_test(NAME Mesh2Fab.Benchmark.JointInferenceRuns COMMAND BenchmarkJointInference --quick)

add_executable(BenchmarkAngleOptimization BenchmarkAngleOptimization.cxx)
target_link_libraries(BenchmarkAngleOptimization PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkAngleOptimization PRIVATE ${MESH2FAB_WARNING_FLAGS})
add_test(NAME Mesh2Fab.Benchmark.AngleOptimizationRuns COMMAND BenchmarkAngleOptimization --quick)

add_executable(BenchmarkPipeline BenchmarkPipeline.cxx)
target_link_libraries(BenchmarkPipeline PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkPipeline PRIVATE ${MESH2FAB_WARNING_FLAGS})
target_compile_definitions(BenchmarkPipeline PRIVATE MESH2FAB_DATA_DIR="${PROJECT_SOURCE_DIR}/Data")
add_test(NAME Mesh2Fab.Benchmark.PipelineRuns COMMAND BenchmarkPipeline)

add_executable(BenchmarkManyParts BenchmarkManyParts.cxx)
target_link_libraries(BenchmarkManyParts PRIVATE Mesh2FabBenchmarkModels)
target_compile_options(BenchmarkManyParts PRIVATE ${MESH2FAB_WARNING_FLAGS})

# (Reads a .vtpc database: the VTK layer, not in a core-only build.)
if(TARGET Mesh2Fab::Filters)
  add_executable(BenchmarkRealData BenchmarkRealData.cxx)
  target_link_libraries(BenchmarkRealData PRIVATE Mesh2FabBenchmarkModels Mesh2Fab::Filters)
  target_compile_options(BenchmarkRealData PRIVATE ${MESH2FAB_WARNING_FLAGS})
  if(MESH2FAB_REAL_DATABASE)
    add_test(NAME Mesh2Fab.Benchmark.RealDataRuns
      COMMAND BenchmarkRealData "${MESH2FAB_REAL_DATABASE}" --quick)
  endif()
endif()
