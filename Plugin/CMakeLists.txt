paraview_add_plugin(Mesh2Fab
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES Mesh2Fab::Filters
  SERVER_MANAGER_XML Mesh2Fab.xml)

# The ParaView macro that builds the whole pipeline (Macros > Import new macro).
install(FILES Macros/Mesh2FabPipeline.py DESTINATION "${CMAKE_INSTALL_DATADIR}/mesh2fab/macros")
