"""Baseline image of the plugin's composite filter on the hex nut, rendered by pvpython.

Usage: pvpython --no-mpi TestPluginImage.py PLUGIN DATA_DIR SCRATCH_DIR
Needs an X display (xvfb-run). Compares with Data/Baseline/PluginHexnutRemeshed.png by vtkTesting's
image difference, threshold 0.05; on failure the test and difference images are in SCRATCH_DIR. A
missing baseline fails (vtkTesting would store the image as the baseline and pass).
"""
import os
import sys

from paraview import simple
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

PLUGIN, DATA, SCRATCH = sys.argv[1:4]
NAME = "PluginHexnutRemeshed"
THRESHOLD = 0.05

simple.LoadPlugin(PLUGIN, remote=False, ns=globals())
os.makedirs(SCRATCH, exist_ok=True)

mesh = simple.XMLPolyDataReader(FileName=[os.path.join(DATA, "Models", "hexnut.vtp")])
features = QuadMeshingFeatureFile(  # noqa: F821
    FileName=os.path.join(DATA, "Models", "hexnut-features.json"))
quads = TemplateQuadRemesher(Input=mesh, Features=features)  # noqa: F821

view = simple.CreateRenderView()
view.ViewSize = [600, 450]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
display = simple.Show(quads, view)
display.SetRepresentationType("Surface With Edges")
simple.ColorBy(display, ("CELLS", "TemplatePatch"))
display.LookupTable = simple.GetColorTransferFunction("TemplatePatch")
display.LookupTable.ApplyPreset("Rainbow Uniform", True)
display.LookupTable.RescaleTransferFunction(0.0, 40.0)
view.CameraPosition = [1.2, 1.6, 2.4]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.ResetCamera()
simple.Render(view)

image = os.path.join(SCRATCH, NAME + ".png")
simple.SaveScreenshot(image, view, ImageResolution=[600, 450])
baseline = os.path.join(DATA, "Baseline", NAME + ".png")
if not os.path.exists(baseline):
    sys.exit("missing baseline %s; the image rendered now is %s (check it, then copy it there)"
             % (baseline, image))
png = vtkPNGReader()
png.SetFileName(image)
testing = vtkTesting()
for argument in ("-D", DATA, "-V", os.path.join("Baseline", NAME + ".png"), "-T", SCRATCH):
    testing.AddArgument(argument)
result = testing.RegressionTest(png, THRESHOLD)
# The view's OpenGL context must go before the interpreter tears down X (GLXBadContext otherwise).
simple.Delete(view)
del view
sys.exit(0 if result == vtkTesting.PASSED else 1)
