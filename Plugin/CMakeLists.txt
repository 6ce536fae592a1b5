paraview_add_plugin(Mesh2Fab
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES Mesh2Fab::Filters
  SOURCES Mesh2FabPluginSettings.cxx Mesh2FabPluginSettings.h
  INITIALIZERS mesh2fabPluginSettings
  EXTRA_INCLUDES Mesh2FabPluginSettings.h
  SERVER_MANAGER_XML Mesh2Fab.xml)
# The colour maps are settings (Mesh2FabPluginSettings.h).
target_link_libraries(Mesh2Fab PRIVATE ParaView::RemotingServerManager)
target_include_directories(Mesh2Fab PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# The ParaView macro that builds the whole pipeline (Macros > Import new macro).
install(FILES Macros/Mesh2FabPipeline.py DESTINATION "${CMAKE_INSTALL_DATADIR}/mesh2fab/macros")
