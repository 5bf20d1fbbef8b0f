"""The Python wrapping: a small pipeline through the package templatequadmeshing.

Usage: python3 TestPythonPackage.py DATA_DIR (with the build's site-packages on PYTHONPATH), or the
same under pvpython. Reads the hex nut and its features, remeshes it, checks the all-quad result;
checks the ParaView plugin's documented defaults against the classes'.
"""
import os
import sys
import unittest
import xml.etree.ElementTree as ElementTree

from vtkmodules.vtkCommonDataModel import VTK_QUAD
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import templatequadmeshing as tqm

DATA = sys.argv[1]


class PythonPackage(unittest.TestCase):
    def test_remesher_pipeline(self):
        mesh = vtkXMLPolyDataReader()
        mesh.SetFileName(os.path.join(DATA, "Models", "hexnut.vtp"))
        features = tqm.vtkFeatureJSONReader()
        features.SetFileName(os.path.join(DATA, "Models", "hexnut-features.json"))
        features.SetMeshConnection(mesh.GetOutputPort())
        remesher = tqm.vtkTemplateQuadRemesher()
        remesher.SetInputConnection(0, mesh.GetOutputPort())
        remesher.SetFeaturesConnection(features.GetOutputPort())
        remesher.SetNumberOfIterations(10)
        remesher.SetConvergenceTolerance(0)  # all 10 sweeps
        remesher.Update()
        quads = remesher.GetOutput()
        self.assertGreater(quads.GetNumberOfCells(), 0)
        self.assertTrue(all(quads.GetCellType(c) == VTK_QUAD for c in range(quads.GetNumberOfCells())))
        self.assertEqual(quads.GetFieldData().GetArray("SmoothingIterations").GetTuple1(0), 10)
        quality = tqm.vtkQuadMeshQuality()
        quality.SetInputConnection(remesher.GetOutputPort())
        quality.Update()
        self.assertGreater(quality.GetOutput().GetFieldData().GetArray("MinScaledJacobian").GetTuple1(0), 0)

    def test_errors_are_reported_not_raised(self):
        features = tqm.vtkFeatureJSONReader()
        features.SetFileName(os.path.join(DATA, "Models", "hexnut-features.json"))
        features.GlobalWarningDisplayOff()
        self.assertEqual(features.GetExecutive().Update(), 0)  # vertex ids need the mesh
        features.RequireMeshOff()
        self.assertEqual(features.GetExecutive().Update(), 1)
        self.assertGreater(features.GetOutput().GetNumberOfPoints(), 0)

    def test_plugin_defaults_are_the_classes_defaults(self):
        # Every single-valued number the plugin's XML gives a default for, on a fresh object of the
        # proxy's class (its getter): a default changed in C++ must change in the XML (and its
        # documentation) too. Properties the user never sees are the proxy's own settings.
        plugin = os.path.join(DATA, os.pardir, "Plugins", "ParaView", "TemplateQuadMeshing.xml")
        checked = 0
        for proxy in ElementTree.parse(plugin).getroot().iter("SourceProxy"):
            make = getattr(tqm, proxy.get("class", ""), None)
            if make is None:
                continue
            instance = make()
            for prop in proxy:
                command, default = prop.get("command", ""), prop.get("default_values")
                if (not prop.tag.endswith("VectorProperty") or prop.tag.startswith("String")
                        or not command.startswith("Set") or default is None or len(default.split()) != 1
                        or prop.get("panel_visibility") == "never"):
                    continue
                with self.subTest(proxy=proxy.get("name"), property=prop.get("name")):
                    value = float(getattr(instance, "Get" + command[3:])())
                    self.assertAlmostEqual(value, float(default), delta=1e-12 * max(1.0, abs(value)))
                    checked += 1
        self.assertGreater(checked, 50)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
