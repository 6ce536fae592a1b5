# Cross-stage, command-line, Python and plugin tests.
set(mesh2fab_python_path "${CMAKE_BINARY_DIR}/${MESH2FAB_PYTHON_DESTINATION}")
set(mesh2fab_library_path "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(mesh2fab_data "${CMAKE_SOURCE_DIR}/Data")
set(mesh2fab_shared_data "${CMAKE_SOURCE_DIR}/../shared/data/ikea-manuals-at-work")
set(mesh2fab_python_env
  "PYTHONPATH=${mesh2fab_python_path}"
  "LD_LIBRARY_PATH=${mesh2fab_library_path}"
  "MESH2FAB_DATA=${mesh2fab_data}"
  "MESH2FAB_SHARED_DATA=${mesh2fab_shared_data}")

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Apps)
add_subdirectory(Benchmarks)
add_subdirectory(Fuzz)
add_subdirectory(GUI)

# Install into a fresh prefix and build a downstream program against it.
add_test(NAME Mesh2Fab.Install.Downstream
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/Install/test_install.sh" "${CMAKE_BINARY_DIR}" "${CMAKE_SOURCE_DIR}")
set_tests_properties(Mesh2Fab.Install.Downstream PROPERTIES TIMEOUT 900)
