"""Make the bundled default model: a hexagonal nut and its feature points/curves.

Run with ParaView's python:
    pvpython --no-mpi Utilities/make-default-model.py Data/Models
Writes hexnut.vtp (closed genus-1 triangle mesh, outward normals) and
hexnut-features.json ({"sites": [...], "curves": [[...], ...]}, 0-based point
ids). Fully deterministic: no random numbers, so reruns give identical bytes.
"""
import json
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersCore import (vtkAppendPolyData, vtkCleanPolyData,
                                       vtkDelaunay2D, vtkPolyDataNormals)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

R_OUT = 1.0      # circumradius of the hexagon
R_HOLE = 0.45    # radius of the hole
HEIGHT = 0.6
N_EDGE = 20      # segments per hexagon edge; also the cap lattice spacing
N_HOLE = 60      # segments around the hole; a multiple of 3 for the sites
N_ROWS = 14      # wall row intervals: even so both ends are unstaggered, and
                 # N_ROWS / 2 odd so the sites sit on a staggered row
SITE_STEP = 2    # sites at 15, 135, 255 degrees: off every symmetry plane
CIRCLE_START = 4  # the hole circles start (and are cut in thirds) at 24, 144, 264
                  # degrees, off every symmetry plane, so no four cells meet at a point

H = R_OUT / N_EDGE
ZS = [-HEIGHT / 2 + HEIGHT * m / N_ROWS for m in range(N_ROWS + 1)]
CORNERS = [(R_OUT * math.cos(k * math.pi / 3), R_OUT * math.sin(k * math.pi / 3))
           for k in range(6)]


def fail(msg):
    sys.exit("make-default-model: " + msg)


def hex_point(k, t):
    """Point at parameter t of hexagon edge k; t = 0 gives the corner exactly."""
    (x0, y0), (x1, y1) = CORNERS[k], CORNERS[(k + 1) % 6]
    return (x0 + (x1 - x0) * t, y0 + (y1 - y0) * t)


def hole_point(i):
    a = 2 * math.pi * i / N_HOLE
    return (R_HOLE * math.cos(a), R_HOLE * math.sin(a))


# Each crease is sampled once here and reused by both pieces that meet there,
# so the coordinates are bit-identical and merge with zero tolerance.
HEX_RING = [hex_point(k, j / N_EDGE) for k in range(6) for j in range(N_EDGE)]
HOLE_RING = [hole_point(i) for i in range(N_HOLE)]


def make_polydata(points, triangles):
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.asarray(points, dtype=np.float64), deep=True))
    cells = vtkCellArray()
    for tri in triangles:
        cells.InsertNextCell(3, tri)
    pd = vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(cells)
    return pd


def zip_rows(pts, a, b):
    """Triangulate the strip between point rows a and b (index lists, aligned at
    both ends), always taking the shorter diagonal so triangles stay compact."""
    tris, i, j = [], 0, 0
    while i < len(a) - 1 or j < len(b) - 1:
        if j == len(b) - 1 or (i < len(a) - 1 and math.dist(pts[a[i + 1]], pts[b[j]])
                               <= math.dist(pts[a[i]], pts[b[j + 1]])):
            tris.append((a[i], a[i + 1], b[j]))
            i += 1
        else:
            tris.append((a[i], b[j + 1], b[j]))
            j += 1
    return tris


def outer_wall(k):
    """Wall below hexagon edge k; odd rows are staggered by half a step but keep
    both corners, so the vertical creases are made of mesh edges."""
    pts, rows = [], []
    for m, z in enumerate(ZS):
        if m % 2 == 0:
            ts = [j / N_EDGE for j in range(N_EDGE)]
        else:
            ts = [0.0] + [(j + 0.5) / N_EDGE for j in range(N_EDGE)]
        xy = [HEX_RING[k * N_EDGE]] + [hex_point(k, t) for t in ts[1:]]
        xy.append(HEX_RING[((k + 1) * N_EDGE) % len(HEX_RING)])
        rows.append(list(range(len(pts), len(pts) + len(xy))))
        pts += [(x, y, z) for x, y in xy]
    tris = []
    for lo, hi in zip(rows, rows[1:]):
        tris += zip_rows(pts, lo, hi)
    return make_polydata(pts, tris)


def hole_wall():
    pts, rows = [], []
    for m, z in enumerate(ZS):
        xy = HOLE_RING if m % 2 == 0 else [hole_point(i + 0.5) for i in range(N_HOLE)]
        rows.append(list(range(len(pts), len(pts) + N_HOLE)))
        pts += [(x, y, z) for x, y in xy]
    tris = []
    for lo, hi in zip(rows, rows[1:]):
        tris += zip_rows(pts, lo + lo[:1], hi + hi[:1])
    return make_polydata(pts, tris)


def cap(z):
    """Delaunay cap over the crease samples plus an equilateral lattice whose
    spacing matches the hexagon sampling (the hexagon edges lie on lattice lines)."""
    pts = [(x, y, z) for x, y in HEX_RING + HOLE_RING]
    apothem = R_OUT * math.sqrt(3) / 2
    normals = [(math.cos(a), math.sin(a)) for a in
               (math.pi / 6 + k * math.pi / 3 for k in range(6))]
    n = int(R_OUT / H) + 2
    for j in range(-n, n + 1):
        for i in range(-2 * n, 2 * n + 1):
            x, y = (i + j / 2) * H, j * H * math.sqrt(3) / 2
            inside = min(apothem - x * nx - y * ny for nx, ny in normals)
            # Margins keep lattice points clear of the crease samples.
            if inside > 0.5 * H and math.hypot(x, y) > R_HOLE + 0.6 * H:
                pts.append((x, y, z))
    n_hex = len(HEX_RING)
    bounds = vtkCellArray()
    bounds.InsertNextCell(n_hex, range(n_hex))                  # CCW: keep inside
    bounds.InsertNextCell(N_HOLE, range(n_hex + N_HOLE - 1, n_hex - 1, -1))  # CW: hole
    pd = make_polydata(pts, [])
    src = vtkPolyData()
    src.SetPoints(pd.GetPoints())
    src.SetPolys(bounds)
    dela = vtkDelaunay2D()
    dela.SetInputData(pd)
    dela.SetSourceData(src)
    dela.Update()
    return dela.GetOutput()


def build_mesh():
    append = vtkAppendPolyData()
    for piece in [cap(ZS[0]), cap(ZS[-1]), hole_wall()] + [outer_wall(k) for k in range(6)]:
        append.AddInputData(piece)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(append.GetOutputPort())
    clean.SetTolerance(0.0)
    clean.SetOutputPointsPrecision(vtkCleanPolyData.DOUBLE_PRECISION)
    normals = vtkPolyDataNormals()
    normals.SetInputConnection(clean.GetOutputPort())
    normals.SplittingOff()
    normals.ConsistencyOn()
    # Cells are only reoriented while normals are computed, so keep point
    # normals on; the arrays themselves are dropped below.
    normals.AutoOrientNormalsOn()
    normals.Update()
    mesh = vtkPolyData()
    mesh.SetPoints(normals.GetOutput().GetPoints())
    mesh.SetPolys(normals.GetOutput().GetPolys())  # geometry only, no arrays
    return mesh


def check_mesh(points, tris):
    """Fail loudly unless the mesh is a closed, oriented, connected genus-1 surface."""
    n_pts = len(points)
    if len({tuple(p) for p in points}) != n_pts:
        fail("duplicate points")
    if len(np.unique(tris)) != n_pts:
        fail("unreferenced points")
    directed = {}
    for t in tris:
        if len(set(t)) != 3:
            fail("degenerate triangle")
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            directed[e] = directed.get(e, 0) + 1
    if any(c != 1 for c in directed.values()) or any(
            (b, a) not in directed for a, b in directed):
        fail("not closed, manifold and consistently oriented")
    n_edges = len(directed) // 2
    chi = n_pts - n_edges + len(tris)
    parent = list(range(n_pts))

    def root(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v
    for a, b in directed:
        parent[root(a)] = root(b)
    if len({root(v) for v in range(n_pts)}) != 1 or chi != 0:
        fail(f"expected one component with chi 0, got chi {chi}")
    p = points[tris]
    volume = np.einsum("ij,ij->i", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6
    if volume <= 0:
        fail("normals point inwards")
    return {frozenset(e) for e in directed}, chi


def min_angle_deg(points, tris):
    p = points[tris]
    u, v = np.roll(p, -1, axis=1) - p, np.roll(p, 1, axis=1) - p
    cos = (u * v).sum(2) / np.linalg.norm(u, axis=2) / np.linalg.norm(v, axis=2)
    return np.degrees(np.arccos(cos.max()))


def features(points):
    ids = {tuple(p): i for i, p in enumerate(points.tolist())}
    ring = HEX_RING + HEX_RING[:1]
    curves = [[ids[(*xy, z)] for xy in ring[k * N_EDGE:(k + 1) * N_EDGE + 1]]
              for z in (ZS[-1], ZS[0]) for k in range(6)]
    curves += [[ids[(*CORNERS[k], z)] for z in reversed(ZS)] for k in range(6)]
    circle = HOLE_RING[CIRCLE_START:] + HOLE_RING[:CIRCLE_START + 1]
    curves += [[ids[(*xy, z)] for xy in circle] for z in (ZS[-1], ZS[0])]
    sites = [ids[(*hole_point(SITE_STEP + 0.5 + s * N_HOLE // 3), ZS[N_ROWS // 2])]
             for s in range(3)]
    return sites, curves


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: pvpython --no-mpi make-default-model.py OUTPUT_FOLDER")
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    mesh = build_mesh()
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    tris = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    if mesh.GetPolys().GetNumberOfCells() * 3 != tris.size:
        fail("non-triangle cells")
    edges, chi = check_mesh(points, tris)
    sites, curves = features(points)
    for c in curves:
        if any(frozenset(e) not in edges for e in zip(c, c[1:])):
            fail(f"curve {c[:3]}... leaves the mesh edges")

    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(out_dir, "hexnut.vtp"))
    writer.SetInputData(mesh)
    writer.SetDataModeToAppended()
    writer.EncodeAppendedDataOff()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        fail("writing hexnut.vtp failed")
    # One curve per line keeps the file readable and diffs small.
    with open(os.path.join(out_dir, "hexnut-features.json"), "w") as f:
        f.write('{\n  "sites": %s,\n  "curves": [\n' % json.dumps(sites))
        f.write(",\n".join("    " + json.dumps(c) for c in curves))
        f.write("\n  ]\n}\n")
    print(f"hexnut: V={len(points)} T={len(tris)} chi={chi} curves={len(curves)} "
          f"sites={len(sites)} min_angle={min_angle_deg(points, tris):.1f}deg")


if __name__ == "__main__":
    main()
