# The VTK layer: thin filters that convert data and call the algorithms in Core/.
set(classes
  vtkBaseTriangulation
  vtkFeatureJSONReader
  vtkHarmonicCellDecomposition
  vtkIndexedOBJReader
  vtkMeshTextReader
  vtkOFFReader
  vtkPLYMeshReader
  vtkQuadMeshQuality
  vtkQuadMeshSmoothing
  vtkQuadTemplateArrangement
  vtkSurfaceFeaturesAlgorithm
  vtkTemplateQuadRemesher)

vtk_module_add_module(TemplateQuadMeshing::Filters
  CLASSES ${classes}
  SOURCES CoarseToFineFallback.cxx DecompositionFieldData.cxx PolyDataAdapters.cxx
    SMPParallelFor.cxx
  PRIVATE_HEADERS CoarseToFineFallback.h DecompositionFieldData.h PolyDataAdapters.h
    SMPParallelFor.h TextTokens.h)
vtk_module_link(TemplateQuadMeshing::Filters PRIVATE TemplateQuadMeshingCore)
vtk_module_compile_options(TemplateQuadMeshing::Filters PRIVATE ${TQM_WARNING_FLAGS})
