# A fuzz target for the OBJ part reader feeding part analysis; a short run is a
# test (longer runs by hand: build/bin/FuzzObjParts --seconds 600 Testing/Fuzz/corpus).
add_executable(FuzzObjParts FuzzObjParts.cxx)
target_link_libraries(FuzzObjParts PRIVATE Mesh2Fab::Core)
target_compile_options(FuzzObjParts PRIVATE ${MESH2FAB_WARNING_FLAGS})
add_test(NAME Mesh2Fab.Fuzz.ObjParts
  COMMAND FuzzObjParts --seconds 10 --seed 1 "${CMAKE_CURRENT_SOURCE_DIR}/corpus"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")

# The part reader on PLY, STL and VTP input (VTK's readers behind our checks).
if(NOT MESH2FAB_CORE_ONLY)
  add_executable(FuzzPartReader FuzzPartReader.cxx)
  target_link_libraries(FuzzPartReader PRIVATE Mesh2Fab::Filters)
  target_compile_options(FuzzPartReader PRIVATE ${MESH2FAB_WARNING_FLAGS})
  add_test(NAME Mesh2Fab.Fuzz.PartReader
    COMMAND FuzzPartReader --seconds 20 --seed 1 "${CMAKE_CURRENT_SOURCE_DIR}/readers"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endif()
