# Python: the package from /usr/bin/python3 and from pvpython, the plugin in
# ParaView, and the analysis of real models.
find_program(MESH2FAB_PVPYTHON pvpython)
set(system_python /usr/bin/python3)

add_test(NAME Mesh2Fab.Python.Import
  COMMAND ${system_python} "${CMAKE_CURRENT_SOURCE_DIR}/test_import.py")
add_test(NAME Mesh2Fab.Python.RealData
  COMMAND ${system_python} "${CMAKE_CURRENT_SOURCE_DIR}/test_real_data.py")
set_tests_properties(Mesh2Fab.Python.Import Mesh2Fab.Python.RealData PROPERTIES
  ENVIRONMENT "${mesh2fab_python_env}")
set_tests_properties(Mesh2Fab.Python.RealData PROPERTIES SKIP_RETURN_CODE 77)

if (MESH2FAB_PVPYTHON)
  add_test(NAME Mesh2Fab.Python.PvpythonImport
    COMMAND ${MESH2FAB_PVPYTHON} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/test_import.py")
  add_test(NAME Mesh2Fab.Python.Plugin
    COMMAND ${MESH2FAB_PVPYTHON} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py"
      "$<TARGET_FILE:Mesh2Fab>")
  add_test(NAME Mesh2Fab.Python.Macro
    COMMAND ${MESH2FAB_PVPYTHON} --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/test_macro.py"
      "$<TARGET_FILE:Mesh2Fab>" "${CMAKE_SOURCE_DIR}/Plugin/Macros/Mesh2FabPipeline.py"
      "${mesh2fab_data}/ikea/table_lack")
  set_tests_properties(Mesh2Fab.Python.PvpythonImport Mesh2Fab.Python.Plugin Mesh2Fab.Python.Macro PROPERTIES
    ENVIRONMENT "${mesh2fab_python_env}" LABELS "render" RESOURCE_LOCK display)
endif ()

add_test(NAME Mesh2Fab.Python.PluginDefaults
  COMMAND ${system_python} "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_defaults.py"
    "${CMAKE_SOURCE_DIR}/Plugin/Mesh2Fab.xml")
set_tests_properties(Mesh2Fab.Python.PluginDefaults PROPERTIES ENVIRONMENT "${mesh2fab_python_env}")

add_test(NAME Mesh2Fab.Python.ReadmeExamples
  COMMAND ${system_python} "${CMAKE_CURRENT_SOURCE_DIR}/test_readme.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(Mesh2Fab.Python.ReadmeExamples PROPERTIES ENVIRONMENT "${mesh2fab_python_env}")

add_test(NAME Mesh2Fab.Python.BadInput
  COMMAND ${system_python} "${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.py")
set_tests_properties(Mesh2Fab.Python.BadInput PROPERTIES ENVIRONMENT "${mesh2fab_python_env}"
  TIMEOUT 600)
