# The algorithms of Mesh2Fab, free of VTK: Eigen, CGAL (and Ceres for the
# angle stage). A static, position-independent library linked into the VTK
# module, the command line and the unit tests.
set(mesh2fab_core_sources
  AngleOptimization.cxx
  Assembly.cxx
  BeliefPropagation.cxx
  BinaryFile.cxx
  Fabrication.cxx
  Furniture.cxx
  Geometry.cxx
  JointForming.cxx
  JointInference.cxx
  Joints.cxx
  Members.cxx
  SolidMembers.cxx
  MeshIndex.cxx
  MaterialSuggestion.cxx
  Model.cxx
  ModelFile.cxx
  ObjParts.cxx
  Outline.cxx
  OrientedBoxFit.cxx
  Parallel.cxx
  PartAnalysis.cxx
  PartRefinement.cxx
  Primitives.cxx
  Reform.cxx
  Similarity.cxx
  TagFile.cxx
  Stock.cxx
  DesignCheck.cxx
  Training.cxx
  StagedFolder.cxx
  Workshop.cxx
  WorkshopDrawing.cxx)
set(mesh2fab_core_headers
  AngleOptimization.h
  Assembly.h
  BeliefPropagation.h
  BinaryFile.h
  DisjointSets.h
  Fabrication.h
  Furniture.h
  Geometry.h
  JointForming.h
  JointInference.h
  Joints.h
  Members.h
  MeshIndex.h
  MaterialSuggestion.h
  Model.h
  ModelFile.h
  ObjParts.h
  Outline.h
  OrientedBoxFit.h
  Parallel.h
  PartAnalysis.h
  PartRefinement.h
  Primitives.h
  Reform.h
  Similarity.h
  TagFile.h
  Stock.h
  DesignCheck.h
  Training.h
  StagedFolder.h
  Status.h
  Workshop.h)

# The project's stock table, compiled in (Stock.cxx); a user may give their own file.
set(mesh2fab_stock_file "${PROJECT_SOURCE_DIR}/Data/stock.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${mesh2fab_stock_file}")
file(READ "${mesh2fab_stock_file}" MESH2FAB_STOCK_JSON)
configure_file(StockDefault.h.in "${CMAKE_CURRENT_BINARY_DIR}/StockDefault.h" @ONLY)
# The catalogue of stock to buy (Workshop.cxx), compiled in the same way.
set(mesh2fab_catalogue_file "${PROJECT_SOURCE_DIR}/Data/workshop.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${mesh2fab_catalogue_file}")
file(READ "${mesh2fab_catalogue_file}" MESH2FAB_CATALOGUE_JSON)
configure_file(WorkshopDefault.h.in "${CMAKE_CURRENT_BINARY_DIR}/WorkshopDefault.h" @ONLY)

add_library(Mesh2FabCore STATIC ${mesh2fab_core_sources} ${mesh2fab_core_headers})
add_library(Mesh2Fab::Core ALIAS Mesh2FabCore)
set_target_properties(Mesh2FabCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(Mesh2FabCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mesh2fab/Core>")
find_package(Threads REQUIRED)
# Ceres: Debian's CMake package points at its static, non position-independent
# library; the core goes into shared libraries, so it links the shared one with
# the package's include folders and dependencies.
find_package(Ceres REQUIRED)
find_library(MESH2FAB_CERES_SHARED_LIBRARY
  NAMES ${CMAKE_SHARED_LIBRARY_PREFIX}ceres${CMAKE_SHARED_LIBRARY_SUFFIX} ceres
  HINTS "${Ceres_DIR}/../../")
if (NOT MESH2FAB_CERES_SHARED_LIBRARY)
  set(MESH2FAB_CERES_SHARED_LIBRARY Ceres::ceres)
endif ()
add_library(mesh2fab_ceres INTERFACE)
target_include_directories(mesh2fab_ceres SYSTEM INTERFACE
  $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(mesh2fab_ceres INTERFACE "${MESH2FAB_CERES_SHARED_LIBRARY}" glog::glog Eigen3::Eigen)
# cairo draws the workshop's cutting diagrams (SVG, PDF, PNG).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MESH2FAB_CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
target_link_libraries(Mesh2FabCore
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json $<BUILD_INTERFACE:mesh2fab_ceres>
    $<BUILD_INTERFACE:PkgConfig::MESH2FAB_CAIRO>)
target_compile_options(Mesh2FabCore PRIVATE ${MESH2FAB_WARNING_FLAGS})
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # CGAL's exact predicates need the default rounding behaviour.
  target_compile_options(Mesh2FabCore PRIVATE -frounding-math)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
