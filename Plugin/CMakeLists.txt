paraview_add_plugin(Mesh2Fab
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES Mesh2Fab::Filters
  SERVER_MANAGER_XML Mesh2Fab.xml)
