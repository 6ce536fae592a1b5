cmake_minimum_required(VERSION 3.16)
project(Mesh2Fab VERSION 0.1.0 LANGUAGES C CXX)

# Mesh2Fab: reforming furniture models for material-specific fabrication
# (Yang, Wang, Mitra). A VTK-free algorithm library (Filters/Core), a VTK
# module of filters (Filters), a ParaView plugin (Plugin), the Python package
# `mesh2fab`, and the command line `mesh2fab` (Apps).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(MESH2FAB_ENABLE_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The algorithms alone (Filters/Core, their tests, benchmarks and fuzz target),
# without VTK and ParaView: what the sanitizer build of Scripts/test.sh builds.
option(MESH2FAB_CORE_ONLY "Build only the VTK-free core, its tests and benchmarks" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
include(CTest)

set(MESH2FAB_WARNING_FLAGS)
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(MESH2FAB_WARNING_FLAGS -Wall -Wextra)
endif ()
if (MESH2FAB_ENABLE_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if (BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif ()

add_subdirectory(Filters/Core)
if (MESH2FAB_CORE_ONLY)
  if (BUILD_TESTING)
    add_subdirectory(Testing/Benchmarks)
    add_subdirectory(Testing/Fuzz)
  endif ()
  return()
endif ()

# The VTK layer is built against ParaView's bundled VTK (Debian's ParaView
# 5.11), as a module that is also a ParaView plugin and a Python package.
find_package(ParaView 5.10 REQUIRED)
find_package(Python3 COMPONENTS Interpreter Development REQUIRED)

vtk_module_scan(
  MODULE_FILES     "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES  Mesh2Fab::Filters
  PROVIDES_MODULES mesh2fab_modules
  ENABLE_TESTS     "${BUILD_TESTING}")
vtk_module_build(
  MODULES          ${mesh2fab_modules}
  INSTALL_EXPORT   Mesh2FabTargets
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/mesh2fab"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Mesh2Fab"
  TEST_INPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Data"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Data")

set(MESH2FAB_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
vtk_module_wrap_python(
  MODULES            ${mesh2fab_modules}
  TARGET             Mesh2Fab::Python
  WRAPPED_MODULES    mesh2fab_wrapped_modules
  INSTALL_EXPORT     Mesh2FabPython
  PYTHON_PACKAGE     "mesh2fab"
  MODULE_DESTINATION "${MESH2FAB_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  CMAKE_DESTINATION  "${CMAKE_INSTALL_LIBDIR}/cmake/Mesh2Fab"
  BUILD_STATIC       OFF
  INSTALL_HEADERS    OFF)
add_subdirectory(Python)

paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  mesh2fab_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-plugins"
  PLUGINS ${mesh2fab_plugins})

add_subdirectory(Apps/mesh2fab)

# The CMake package: find_package(Mesh2Fab) from an installed tree.
include(CMakePackageConfigHelpers)
set(MESH2FAB_DATABASE_INSTALL "${CMAKE_INSTALL_DATADIR}/mesh2fab/database.vtpc")
set(MESH2FAB_PLUGIN_INSTALL "${CMAKE_INSTALL_LIBDIR}/paraview-plugins/Mesh2Fab/Mesh2Fab.so")
configure_package_config_file(CMake/Mesh2FabConfig.cmake.in
  "${CMAKE_BINARY_DIR}/CMake/Mesh2FabConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Mesh2Fab"
  PATH_VARS MESH2FAB_DATABASE_INSTALL MESH2FAB_PLUGIN_INSTALL)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/CMake/Mesh2FabConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/CMake/Mesh2FabConfig.cmake"
  "${CMAKE_BINARY_DIR}/CMake/Mesh2FabConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Mesh2Fab")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
