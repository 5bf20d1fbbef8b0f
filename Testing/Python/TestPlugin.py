"""The ParaView plugin, loaded headlessly in pvpython: readers, every stage, the composite filter.

Usage: pvpython --no-mpi TestPlugin.py PLUGIN DATA_DIR SHARED_DATA_DIR
Builds the pipeline stage by stage on the bundled hex nut, with its feature file opened through the
plugin's reader, fetches every output and checks sizes, arrays and the all-quad result; then opens
every shared feature file through ParaView's reader lookup.
"""
import json
import os
import sys
import unittest

from paraview import servermanager
from paraview import simple
from vtkmodules.vtkCommonDataModel import VTK_QUAD

PLUGIN, DATA, SHARED = sys.argv[1:4]
simple.LoadPlugin(PLUGIN, remote=False, ns=globals())


def fetch(proxy, port=0):
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy, idx=port)


def arrays(data):
    """Names of the point, cell and field arrays of a dataset."""
    names = set()
    for attributes in (data.GetPointData(), data.GetCellData(), data.GetFieldData()):
        names.update(attributes.GetArrayName(i) for i in range(attributes.GetNumberOfArrays()))
    return names


def field(data, name):
    return data.GetFieldData().GetArray(name).GetTuple1(0)


class Plugin(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.mesh = simple.XMLPolyDataReader(FileName=[os.path.join(DATA, "Models", "hexnut.vtp")])
        cls.features_file = os.path.join(DATA, "Models", "hexnut-features.json")
        cls.features = QuadMeshingFeatureFile(FileName=cls.features_file)  # noqa: F821
        cls.surface = fetch(cls.mesh)
        with open(cls.features_file) as f:
            cls.entries = json.load(f)

    def test_feature_reader_keeps_ids_without_the_mesh(self):
        features = fetch(self.features)
        entries = len(self.entries["sites"]) + sum(len(c) for c in self.entries["curves"])
        self.assertEqual(features.GetNumberOfPoints(), entries)
        self.assertEqual(features.GetNumberOfVerts(), len(self.entries["sites"]))
        self.assertEqual(features.GetNumberOfLines(), len(self.entries["curves"]))
        ids = features.GetPointData().GetArray("MeshVertexId")
        self.assertEqual(ids.GetValue(0), self.entries["sites"][0])

    def test_feature_file_on_mesh_places_the_points(self):
        placed = fetch(FeatureFileOnMesh(Input=self.mesh, FileName=self.features_file))  # noqa: F821
        first = self.entries["sites"][0]
        self.assertEqual(placed.GetPoint(0), self.surface.GetPoint(first))

    def test_stages_one_by_one(self):
        cells = fetch(HarmonicCellDecomposition(Input=self.mesh, Features=self.features))  # noqa: F821
        self.assertEqual(cells.GetNumberOfPoints(), self.surface.GetNumberOfPoints())
        self.assertTrue({"FeatureLabel", "HarmonicMax", "LabelCount", "CellIsDisk"} <= arrays(cells))
        labels = cells.GetPointData().GetArray("FeatureLabel").GetRange()
        self.assertEqual(labels, (0.0, field(cells, "FeatureCount") - 1))

        base = BaseTriangulation(Input=self.mesh, Features=self.features)  # noqa: F821
        triangulation, patches = fetch(base, 0), fetch(base, 1)
        # T of a genus-1 surface: V - E + F = 0, and every triangle has its patch.
        triangles = triangulation.GetNumberOfPolys()
        self.assertGreater(triangles, 0)
        chi = triangulation.GetNumberOfPoints() - triangulation.GetNumberOfLines() + triangles
        self.assertEqual(chi, 0)
        self.assertIn("CurveId", arrays(triangulation))
        self.assertTrue({"BaseTriangle", "BaseCoordinates", "InputTriangle"} <= arrays(patches))
        self.assertEqual(patches.GetCellData().GetArray("BaseTriangle").GetRange(),
                         (0.0, triangles - 1.0))

        quads = QuadTemplateArrangement(  # noqa: F821
            Input=simple.OutputPort(base, 0), PatchLayout=simple.OutputPort(base, 1), Resolution=4)
        stage3 = fetch(quads)
        self.assertTrue({"BaseTriangle", "TemplateType", "FeatureCurve"} <= arrays(stage3))
        self.assert_all_quads_closed_genus_one(stage3)

        smoothed = QuadMeshSmoothing(Input=quads, Surface=self.mesh, Features=self.features)  # noqa: F821
        stage4 = fetch(smoothed)
        self.assertEqual(stage4.GetNumberOfCells(), stage3.GetNumberOfCells())
        self.assertIn("SmoothingIterations", arrays(stage4))

        quality = fetch(QuadMeshQuality(  # noqa: F821
            Input=smoothed, Surface=self.mesh, Features=self.features))
        self.assertGreater(field(quality, "MinScaledJacobian"), 0.0)
        self.assertLess(field(quality, "RelativeHausdorffDistance"), 0.01)
        self.assertLess(field(quality, "RelativeFeatureAlignmentError"), 1e-6)
        self.assertIn("EdgeRatio", arrays(quality))
        self.assertLessEqual(field(quality, "MaxEdgeRatio"), 10.0)  # held to 1:10
        self.assertIn("Bend", arrays(quality))
        self.assertEqual(field(quality, "FoldedOverQuads"), 0)

    def test_composite_filter(self):
        remesher = TemplateQuadRemesher(Input=self.mesh, Features=self.features)  # noqa: F821
        self.assertEqual(remesher.NumberOfIterations, 60)
        self.assertAlmostEqual(remesher.MinEdgeRatio, 0.1)
        result = fetch(remesher)
        self.assert_all_quads_closed_genus_one(result)
        self.assertIn("Resolution", arrays(result))

    def test_composite_filter_on_triangle_strips(self):
        # ParaView's Triangle Strips filter turns the surface into strips: the filters split them
        # again, so no Triangulate filter is needed in between.
        strips = simple.TriangleStrips(Input=self.mesh)
        self.assertEqual(fetch(strips).GetNumberOfPolys(), 0)
        result = fetch(TemplateQuadRemesher(Input=strips, Features=self.features))  # noqa: F821
        self.assert_all_quads_closed_genus_one(result)

    def test_bad_input_gives_an_empty_output(self):
        # A polyline is not a triangle surface: the filter reports it and outputs nothing.
        line = simple.PolyLineSource()
        result = fetch(TemplateQuadRemesher(Input=line, Features=self.features))  # noqa: F821
        self.assertEqual(result.GetNumberOfCells(), 0)

    def assert_all_quads_closed_genus_one(self, quads):
        self.assertGreater(quads.GetNumberOfCells(), 0)
        edges = {}
        for c in range(quads.GetNumberOfCells()):
            self.assertEqual(quads.GetCellType(c), VTK_QUAD)
            ids = quads.GetCell(c).GetPointIds()
            corners = [ids.GetId(k) for k in range(4)]
            for k in range(4):
                edge = tuple(sorted((corners[k], corners[(k + 1) % 4])))
                edges[edge] = edges.get(edge, 0) + 1
        self.assertEqual(set(edges.values()), {2})  # closed and edge-manifold
        chi = quads.GetNumberOfPoints() - len(edges) + quads.GetNumberOfCells()
        self.assertEqual(chi, 0)


class SharedFeatureFiles(unittest.TestCase):
    def test_opened_by_paraview_reader_lookup(self):
        folder = os.path.join(SHARED, "features")
        if not os.path.isdir(folder):
            self.skipTest("no shared data at " + SHARED)
        names = sorted(n for n in os.listdir(folder) if n.endswith(".json"))
        self.assertTrue(names)
        for name in names:
            path = os.path.join(folder, name)
            reader = simple.OpenDataFile(path)
            self.assertIsNotNone(reader, name)
            self.assertEqual(reader.GetXMLName(), "TQMFeatureJSONReader", name)
            with open(path) as f:
                entries = json.load(f)
            expected = len(entries.get("sites", [])) + sum(len(c) for c in entries.get("curves", []))
            self.assertEqual(fetch(reader).GetNumberOfPoints(), expected, name)
            simple.Delete(reader)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
