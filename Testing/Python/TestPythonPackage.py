"""The Python wrapping: a small pipeline through the package templatequadmeshing.

Usage: python3 TestPythonPackage.py DATA_DIR (with the build's site-packages on PYTHONPATH), or the
same under pvpython. Reads the hex nut and its features, remeshes it, checks the all-quad result.
"""
import os
import sys
import unittest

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


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
