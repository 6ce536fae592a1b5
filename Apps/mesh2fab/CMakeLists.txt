find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(X11 REQUIRED)

# Offscreen pictures, shared by the command line and the image tests.
add_library(Mesh2FabPicture STATIC Picture.cxx Picture.h)
target_include_directories(Mesh2FabPicture PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(Mesh2FabPicture PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(Mesh2FabPicture
  PUBLIC Mesh2Fab::Filters VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::IOImage
          VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle
          VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
          X11::X11)
vtk_module_autoinit(TARGETS Mesh2FabPicture MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingContextOpenGL2)
target_compile_options(Mesh2FabPicture PRIVATE ${MESH2FAB_WARNING_FLAGS})

add_executable(mesh2fab main.cxx)
target_link_libraries(mesh2fab PRIVATE Mesh2FabPicture Mesh2Fab::Filters Mesh2Fab::Core
  VTK::IOXML VTK::CommonSystem CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(mesh2fab PRIVATE ${MESH2FAB_WARNING_FLAGS})
set_target_properties(mesh2fab PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# Installed, it finds its libraries beside it (bin/../lib).
set_target_properties(mesh2fab PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS mesh2fab RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The default database, generated at build time from the furniture source (not
# committed), installed beside the plugin, and found by the filters.
add_custom_command(
  OUTPUT "${MESH2FAB_BUILD_DATABASE}"
  COMMAND mesh2fab database build --default --overwrite --out "${MESH2FAB_BUILD_DATABASE}"
  DEPENDS mesh2fab
  COMMENT "Generating the default Mesh2Fab database"
  VERBATIM)
add_custom_target(mesh2fab_default_database ALL DEPENDS "${MESH2FAB_BUILD_DATABASE}")
install(FILES "${MESH2FAB_BUILD_DATABASE}" DESTINATION "${CMAKE_INSTALL_DATADIR}/mesh2fab")
get_filename_component(mesh2fab_database_pieces "${MESH2FAB_BUILD_DATABASE}" NAME_WE)
get_filename_component(mesh2fab_database_folder "${MESH2FAB_BUILD_DATABASE}" DIRECTORY)
install(DIRECTORY "${mesh2fab_database_folder}/${mesh2fab_database_pieces}"
  DESTINATION "${CMAKE_INSTALL_DATADIR}/mesh2fab")

# The real tagged database: the furniture of the IKEA-Manuals-at-Work set (not
# shipped with the project; MESH2FAB_REAL_MODELS names its folder), tagged by
# the files of Data/real. Built when the models are there.
set(MESH2FAB_REAL_MODELS "${CMAKE_SOURCE_DIR}/../shared/data/ikea-manuals-at-work" CACHE PATH
  "The folder of the real models that Data/real tags (Category/model/NN.obj)")
set(MESH2FAB_REAL_DATABASE "" CACHE INTERNAL "")
if(IS_DIRECTORY "${MESH2FAB_REAL_MODELS}")
  file(GLOB_RECURSE mesh2fab_real_tags CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/Data/real/*/mesh2fab-tags.json")
  if(mesh2fab_real_tags)
    set(MESH2FAB_REAL_DATABASE "${CMAKE_BINARY_DIR}/share/mesh2fab/database-real.vtpc" CACHE INTERNAL "")
    add_custom_command(
      OUTPUT "${MESH2FAB_REAL_DATABASE}"
      COMMAND mesh2fab database build --overwrite --out "${MESH2FAB_REAL_DATABASE}"
        --tags-root "${CMAKE_SOURCE_DIR}/Data/real" "${MESH2FAB_REAL_MODELS}"
      DEPENDS mesh2fab ${mesh2fab_real_tags}
      COMMENT "Building the database of real tagged furniture"
      VERBATIM)
    # And the union of both, for `--database` (the default stays the generated
    # one: it does not depend on data outside the repository).
    set(mesh2fab_union_database "${CMAKE_BINARY_DIR}/share/mesh2fab/database-union.vtpc")
    add_custom_command(
      OUTPUT "${mesh2fab_union_database}"
      COMMAND mesh2fab database build --default --overwrite --out "${mesh2fab_union_database}"
        --tags-root "${CMAKE_SOURCE_DIR}/Data/real" "${MESH2FAB_REAL_MODELS}"
      DEPENDS mesh2fab ${mesh2fab_real_tags}
      COMMENT "Building the database of generated and real tagged furniture"
      VERBATIM)
    add_custom_target(mesh2fab_real_database ALL
      DEPENDS "${MESH2FAB_REAL_DATABASE}" "${mesh2fab_union_database}")
  endif()
endif()
