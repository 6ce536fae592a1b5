# A program of someone else's that uses an installed Mesh2Fab.
cmake_minimum_required(VERSION 3.16)
project(Mesh2FabDownstream LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Mesh2Fab 0.1 REQUIRED)
add_executable(downstream downstream.cxx)
target_link_libraries(downstream PRIVATE Mesh2Fab::Filters VTK::CommonCore VTK::CommonDataModel)
target_compile_definitions(downstream PRIVATE MESH2FAB_DATABASE="${Mesh2Fab_DATABASE}")
vtk_module_autoinit(TARGETS downstream MODULES Mesh2Fab::Filters)
