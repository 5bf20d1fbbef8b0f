"""The Quad Meshing pipeline in ParaView, stage by stage, rendered side by side.

Usage: xvfb-run -a pvpython --no-mpi Utilities/paraview-pipeline.py PLUGIN MESH FEATURES OUT.png
(for example build/lib/paraview-5.11/plugins/TemplateQuadMeshing/TemplateQuadMeshing.so
Data/Models/hexnut.vtp Data/Models/hexnut-features.json Data/Images/paraview-pipeline.png).
The same pipeline a user builds from the Filters > Quad Meshing menu: the feature file opened with the
plugin's reader, the harmonic cell decomposition coloured by FeatureLabel (left), and the remeshed
quads coloured by TemplatePatch (right).
"""
import sys

from paraview import simple

plugin, mesh_file, features_file, out = sys.argv[1:5]
simple.LoadPlugin(plugin, remote=False, ns=globals())

mesh = simple.OpenDataFile(mesh_file)
features = QuadMeshingFeatureFile(FileName=features_file)  # noqa: F821
cells = HarmonicCellDecomposition(Input=mesh, Features=features)  # noqa: F821
quads = TemplateQuadRemesher(Input=mesh, Features=features)  # noqa: F821

layout = simple.CreateLayout("Quad Meshing")
views = []
for source, array, representation in ((cells, ("POINTS", "FeatureLabel"), "Surface"),
                                      (quads, ("CELLS", "TemplatePatch"), "Surface With Edges")):
    view = simple.CreateRenderView()
    simple.AssignViewToLayout(view=view, layout=layout)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    display = simple.Show(source, view)
    display.SetRepresentationType(representation)
    simple.ColorBy(display, array)
    lut = simple.GetColorTransferFunction(array[1])
    lut.ApplyPreset("Rainbow Uniform", True)
    display.RescaleTransferFunctionToDataRange(True, False)
    view.CameraPosition = [1.2, 1.6, 2.4]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
    views.append(view)
simple.SaveScreenshot(out, layout, ImageResolution=[1200, 450])
for view in views:  # the OpenGL contexts must go before X is torn down
    simple.Delete(view)
