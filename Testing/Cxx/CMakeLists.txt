# Image baselines: pictures of analysed models, compared with PNGs that were
# looked at before they were committed (Testing/Data/Baseline).
add_executable(Mesh2FabRenderTests Mesh2FabRenderTests.cxx)
target_link_libraries(Mesh2FabRenderTests PRIVATE Mesh2FabPicture Mesh2Fab::Filters
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersSources VTK::CommonTransforms VTK::RenderingCore VTK::TestingRendering VTK::IOImage
  VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS Mesh2FabRenderTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_include_directories(Mesh2FabRenderTests PRIVATE "${CMAKE_SOURCE_DIR}/Filters/Testing/Cxx")
target_compile_options(Mesh2FabRenderTests PRIVATE ${MESH2FAB_WARNING_FLAGS})

foreach (name IN ITEMS FiveBoxTableGraph LackTableGraph GeneratedFurniture
    ReformWoodChairToMetal ReformMetalChairToWood AngleOptimizationLeaningChair
    JointFormingExplodedTable MixedTableReformedToWoodFormed StefanToWoodFormedExploded
    WorkshopExplodedChair WorkshopCuttingDiagram WorkshopPartDrawing)
  add_test(NAME Mesh2Fab.Render.${name}
    COMMAND Mesh2FabRenderTests ${name} "${mesh2fab_data}"
      -V "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/${name}.png"
      -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
  # One X client at a time: the tests share one virtual display.
  set_tests_properties(Mesh2Fab.Render.${name} PROPERTIES LABELS "render" RESOURCE_LOCK display)
endforeach ()
