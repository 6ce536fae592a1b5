# The command line: outputs, exit codes, refusal to overwrite, bad input.
add_test(NAME Mesh2Fab.App.CommandLine
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/test_command_line.py"
    "$<TARGET_FILE:mesh2fab>" "${mesh2fab_data}")
set_tests_properties(Mesh2Fab.App.CommandLine PROPERTIES LABELS "render" RESOURCE_LOCK display)
