# The Python package `mesh2fab`: the wrapped filters plus a small pure-Python layer.
set(mesh2fab_python_files
  __init__.py)
foreach (file IN LISTS mesh2fab_python_files)
  configure_file("${CMAKE_CURRENT_SOURCE_DIR}/mesh2fab/${file}"
    "${CMAKE_BINARY_DIR}/${MESH2FAB_PYTHON_DESTINATION}/mesh2fab/${file}" COPYONLY)
  install(FILES "${CMAKE_CURRENT_SOURCE_DIR}/mesh2fab/${file}"
    DESTINATION "${MESH2FAB_PYTHON_DESTINATION}/mesh2fab")
endforeach ()
