"""Template-based quad meshing: the VTK filters and readers of TemplateQuadMeshing.

Import after VTK (``vtkmodules``, or ParaView's ``paraview.simple``); every class of the module
TemplateQuadMeshing::Filters is here, for example vtkTemplateQuadRemesher and vtkFeatureJSONReader.
"""
from .TemplateQuadMeshingFilters import *  # noqa: F401,F403
