# One plugin library: the module's filters and readers, client-server wrapped, with their proxies.
paraview_add_plugin(TemplateQuadMeshing
  VERSION "${PROJECT_VERSION}"
  MODULES TemplateQuadMeshing::Filters
  SERVER_MANAGER_XML TemplateQuadMeshing.xml
  # The XML documentation needs Qt's development tools, which Debian's paraview-dev does not pull in.
  XML_DOCUMENTATION OFF)
