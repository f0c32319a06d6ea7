# The TensorScope ParaView plugin packages the already built TensorScope
# modules (client-server wrapped here) with their server-manager XML.
paraview_add_plugin(TensorScope
  VERSION            "${PROJECT_VERSION}"
  MODULES            TensorScope::FiltersCore TensorScope::FiltersSources
                     TensorScope::FiltersTopology
                     TensorScope::FiltersStreamlines
                     TensorScope::FiltersGlyphs TensorScope::RenderingGlyphs
                     TensorScope::FiltersNRoSyLIC TensorScope::FiltersNRoSy
                     TensorScope::FiltersNRoSyDesign
  SERVER_MANAGER_XML TensorScopeFilters.xml TensorScopeSources.xml
                     TensorScopeGlyphs.xml TensorScopeNRoSyLIC.xml TensorScopeNRoSy.xml
                     TensorScopeNRoSyDesign.xml)
