# The ParaView GUI itself (not pvpython): the plugin loaded at startup, the
# stages applied from the Mesh2Fab menus by a QtTesting event script, the
# view compared with a baseline by ParaView's own test options. The
# threshold is 1 (the same run gives 0): ParaView's default passed the chair
# reformed to wood instead of metal (an error of 11).
find_program(MESH2FAB_PARAVIEW paraview)
if (MESH2FAB_PARAVIEW AND TARGET Mesh2Fab)
  set(MESH2FAB_GUI_MODEL "${CMAKE_SOURCE_DIR}/Testing/Data/Models/chair_stefan.obj")
  configure_file(ReformStefanInParaView.xml.in
    "${CMAKE_CURRENT_BINARY_DIR}/ReformStefanInParaView.xml" @ONLY)
  file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/output")
  add_test(NAME Mesh2Fab.GUI.ReformStefanToMetal
    COMMAND ${MESH2FAB_PARAVIEW} --dr
      "--plugin-search-paths=$<TARGET_FILE_DIR:Mesh2Fab>" --plugins=Mesh2Fab
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/ReformStefanInParaView.xml"
      "--test-directory=${CMAKE_CURRENT_BINARY_DIR}/output"
      "--test-baseline=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/GuiStefanToMetal.png"
      --test-threshold=1 --exit)
  set_tests_properties(Mesh2Fab.GUI.ReformStefanToMetal PROPERTIES
    ENVIRONMENT "${mesh2fab_python_env}" LABELS "render" RESOURCE_LOCK display TIMEOUT 300)
endif ()
