<ServerManagerConfiguration>
  <!-- Readers: feature files, and meshes whose vertex numbering feature files rely on. -->
  <ProxyGroup name="sources">
    <SourceProxy name="TQMFeatureJSONReader" class="vtkFeatureJSONReader"
      label="Quad Meshing Feature File">
      <Documentation short_help="Reads a feature file (sites and curves) for quad meshing."
        long_help="Reads a JSON feature file into the feature polydata the Quad Meshing filters take.">
        The format is {"sites": [s, ...], "curves": [[p, p, ...], ...]}; each entry is a mesh vertex
        id or a position [x, y, z]. Output: one point per entry, a vertex cell per site, a polyline
        per curve, and the point array MeshVertexId (the vertex id, -1 for a position). The meshing
        filters place an entry with a vertex id on that vertex of their mesh input. Opened on its
        own, a file of vertex ids has no positions (its points are at the origin, with a warning):
        the meshing filters still place them by MeshVertexId; to see them where they are, apply
        the Feature File On Mesh filter to the mesh instead.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The feature file (.json).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="RequireMesh" command="SetRequireMesh" number_of_elements="1"
        default_values="0" panel_visibility="never">
        <BooleanDomain name="bool"/>
        <Documentation>Off here, so that the reader opens a file on its own (the class's default is
          on): vertex ids need no mesh (their points stay at the origin until a filter snaps
          them).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="Quad Meshing Feature Files"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMOFFReader" class="vtkOFFReader" label="OFF Mesh Reader">
      <Documentation short_help="Reads Object File Format (.off) polygon meshes."
        long_help="Reads ASCII OFF (and COFF/NOFF) meshes, keeping the file's vertex numbering.">
        Faces may have any number of corners; comments, vertex and face colours are skipped. A
        malformed file gives an error naming the line and an empty output.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file (.off).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="off" file_description="Object File Format Meshes"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMIndexedOBJReader" class="vtkIndexedOBJReader"
      label="Indexed OBJ Mesh Reader">
      <Documentation short_help="Reads Wavefront OBJ vertices and faces, one point per v line."
        long_help="Reads an OBJ mesh keeping point i as the file's i-th vertex.">
        ParaView's OBJ reader splits vertices where normals or texture coordinates differ, which
        breaks the vertex ids of feature files and cuts the surface apart; this reader keeps the
        file's numbering and ignores normals, texture coordinates, groups and materials.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file (.obj).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="obj" file_description="Wavefront OBJ Meshes (vertex numbering kept)"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMPLYMeshReader" class="vtkPLYMeshReader" label="Checked PLY Mesh Reader">
      <Documentation short_help="Reads the vertices and faces of a PLY file, checking all of it."
        long_help="Reads x, y, z and the face index lists of ASCII or binary PLY files.">
        Every other element and property is skipped; counts larger than the file, indices out of
        range and short bodies are errors naming the element, where ParaView's PLY reader may read
        out of bounds.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The mesh file (.ply).</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ply" file_description="PLY Meshes (checked)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- Properties shared by the filters that read a surface and its features (never shown). -->
  <ProxyGroup name="tqm_base">
    <SourceProxy name="TQMSurfaceFeaturesBase" class="vtkHarmonicCellDecomposition">
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The surface: triangles, or polygons and triangle strips, which are split into triangles
          first (the outputs are on those; a polygon left with no area by corners repeated in a row
          is left out, with a warning); a manifold (every edge in one or two triangles, every
          point's triangles one fan, no two points at one position), consistently oriented, every
          point used.
        </Documentation>
      </InputProperty>
      <InputProperty name="Features" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          The features, any polydata: every point of a vertex cell is a site, every line or polyline
          a curve (for example a Point Source, a Poly Line Source, a Spline Source, or a feature
          file). A point with a non-negative MeshVertexId value is that mesh vertex; any other
          point snaps to the nearest corner of the surface's closest triangle, and must lie within
          Snap Tolerance of the surface. Curves that cross are cut where they cross, and a site on
          a curve cuts it there (the field data FeatureNotes say so).
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="SnapTolerance" command="SetSnapTolerance"
        number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          How far a feature point given by its position may lie from the surface, as a fraction of
          the surface's bounding-box diagonal. Default 0.01.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ClampNegativeWeights" command="SetClampNegativeWeights"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Clamp negative cotangent weights (edges opposite obtuse angles) to zero, so that the
          harmonic functions obey the maximum principle on any mesh. Default on.
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="TQMFeatureFileOnMesh" class="vtkFeatureJSONReader"
      label="Feature File On Mesh">
      <Documentation short_help="Reads a feature file whose vertex ids refer to the input mesh."
        long_help="Reads a JSON feature file, placing vertex ids on the input mesh's points.">
        The same format and output as the Quad Meshing Feature File reader, with every point where
        it belongs; a vertex id outside the mesh is an error naming the entry.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The mesh the file's vertex ids number.</Documentation>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The feature file (.json).</Documentation>
        <Hints>
          <FileChooser extensions="json" file_description="Quad Meshing Feature Files"/>
        </Hints>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMHarmonicCellDecomposition" class="vtkHarmonicCellDecomposition"
      label="Harmonic Cell Decomposition" base_proxygroup="tqm_base"
      base_proxyname="TQMSurfaceFeaturesBase">
      <Documentation short_help="Stage 1: one harmonic function per feature, cells by argmax."
        long_help="Decomposes a triangle surface into one cell per feature by harmonic functions.">
        For n features (sites, curve segments, boundary segments) solves n Laplace problems with
        cotangent weights (h_i = 1 on feature i, 0 on the others) and labels every vertex by the
        largest. Point data: FeatureLabel (the cell), HarmonicMax, FeatureVertex, and with Compute
        Harmonic Fields every function (HarmonicFields). Cell data: LabelCount, JunctionId. Field
        data: the cells' topology (CellIsDisk, CellEulerCharacteristic, ...) and TopologyProblems,
        what keeps the decomposition from giving a base triangulation.
      </Documentation>
      <IntVectorProperty name="ComputeHarmonicFields" command="SetComputeHarmonicFields"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Also output every harmonic function as the n-component point array HarmonicFields, to
          look at them one by one. Default off (memory: one value per vertex and feature).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlockSize" command="SetBlockSize" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Right-hand sides solved together (memory: one value per vertex and right-hand side);
          0 chooses the fastest measured for the factorization: 4 below 50K vertices (simplicial),
          16 above (supernodal). Default 0.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMBaseTriangulation" class="vtkBaseTriangulation"
      label="Base Triangulation" base_proxygroup="tqm_base"
      base_proxyname="TQMSurfaceFeaturesBase">
      <Documentation short_help="Stage 2: the base triangulation T and the map onto it."
        long_help="Builds the base triangulation T of a surface with features, inserting sites until it is valid.">
        T has a vertex per site and curve-segment end and a triangle where three cells meet; every
        curve segment is an edge; edges across from wide patch corners are flipped where that helps
        (FlipAngle). Output 0 (Base Triangulation): T, with CurveId on its edges, Flipped on its
        triangles and FeatureIndex, MeshVertexId, Inserted on its vertices, and field data on how it
        was reached (InsertedSiteCount, Rounds, Refinements, FlipCount) and stage 1's report of the user's own features
        before any site was inserted (InitialClosedBallProperty, InitialTopologyProblems, ...:
        Harmonic Cell Decomposition's names preceded by Initial). Output 1 (Patch Layout): the surface
        cut into one patch per triangle of T, with BaseTriangle, InputTriangle, BaseCoordinates
        (barycentric in the base triangle) and OriginalPointId.
      </Documentation>
      <IntVectorProperty name="AutoInsertSites" command="SetAutoInsertSites"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Insert sites until T is valid; off: fail with an error naming the offending cells.
          Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxRounds" command="SetMaxRounds" number_of_elements="1"
        default_values="40" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>
          Rounds of site insertion before giving up (once a valid T is kept, sooner where the
          same cells have a problem in 8 rounds in a row). Default 40.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxRefinements" command="SetMaxRefinements"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="4"/>
        <Documentation>
          Where the features are denser than the mesh, split every triangle in four and start
          again, at most this many times. Default 2.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxPatchAreaRatio" command="SetMaxPatchAreaRatio"
        number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Patches larger than this many times the median patch get a site, so that quads are of
          similar sizes (at most 6 times; 0: off). Default 4.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FlipAngle" command="SetFlipAngle"
        number_of_elements="1" default_values="150" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="90" max="360"/>
        <Documentation>
          Once the sites are in, a patch corner wider than this many degrees, next to a curve or
          the boundary, is split by flipping the edge of T across from it, where that clearly
          narrows it (the corners the flip merges
          stay below 130 degrees and 30 narrower): the slivers along straight creases. 360: off.
          Default 150.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads for the patch layout, patch by patch. 0: every core (ParaView's own VTK runs its loops on one thread
          unless started with VTK_SMP_BACKEND_IN_USE set; these loops then use std::thread's
          backend, for their own time only); 1: one thread; N: N threads. The output is the same
          for every choice. Default 0.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Base Triangulation" index="0"/>
      <OutputPort name="Patch Layout" index="1"/>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMQuadTemplateArrangement" class="vtkQuadTemplateArrangement"
      label="Quad Template Arrangement">
      <Documentation short_help="Stage 3: pairs T's triangles by matching and lays quad templates."
        long_help="Pairs the triangles of T by graph matching and maps regular and singular templates onto the surface.">
        Matched pairs get the regular template (Resolution x Resolution quads), unmatched
        triangles the singular one (three Resolution/2 grids); edges much shorter than the
        others get fewer (ShortEdgeRatio); with AdaptiveResolution the counts follow the edges'
        lengths (rectangular grids). Cell data: BaseTriangle,
        TemplateType (0 regular, 1 singular), TemplatePatch. Point data: FeatureCurve (-2 on a
        boundary segment, -1 elsewhere), BaseVertex. Field data: PairCount, SingularCount,
        MergedDoubletCount, RotatedDoubletCount, ExtraordinaryVertexCount.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>T: output 0 (Base Triangulation) of the Base Triangulation filter.</Documentation>
      </InputProperty>
      <InputProperty name="PatchLayout" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Output 1 (Patch Layout) of the same Base Triangulation filter.</Documentation>
      </InputProperty>
      <IntVectorProperty name="MatchingMode" command="SetMatchingMode" number_of_elements="1"
        default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Maximum Cardinality"/>
          <Entry value="1" text="Maximum Weight"/>
          <Entry value="2" text="Maximum Weight of Maximum Cardinality"/>
        </EnumerationDomain>
        <Documentation>
          How triangles are paired: fewest singular templates (weights ignored), the heaviest
          matching of any size (the paper's), or the heaviest of those with fewest singular
          templates (default).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
        default_values="4">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>
          Quad edges per edge of T; even where a triangle stays unpaired (with
          AdaptiveResolution: on an edge of mean length, any value). Default 4.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Mu" command="SetMu" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Weight of orthogonality against planarity in the pairing weight. Default 0.8 (the
          paper's 0.5 gave less square corners).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1"
        default_values="10">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Documentation>Sharpness of the pairing weight. Default 10.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConvexPairsOnly" command="SetConvexPairsOnly"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Never pair two triangles whose quad would have a corner wider than about 172 degrees
          (the regular template folds there), measured on the surface where curves or the
          boundary fix both of the quad's sides at the corner (a concave corner between two curves), on the base
          triangulation's straight triangles elsewhere. Default on; off is the paper's pairing.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveDoublets" command="SetRemoveDoublets"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Remove the doublets (interior points with only two quads, which share both of their
          edges, each with a corner of about 180 degrees there; the templates make one at an
          inner base vertex of four triangles whose two pairs' diagonals both end there): merge
          the two quads into one and drop the point, or, where the point is one of the user's
          features or lies on a curve, rotate an edge of the two quads so that it gets a third.
          Default on; off leaves the templates as they are.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdaptiveResolution" command="SetAdaptiveResolution"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Give every edge of the base triangulation quad edges by its length (Resolution times
          the square root of its length over the mean; equal on the opposite sides of paired
          quads, even around unpaired triangles) instead of Resolution on every edge (the
          paper's). Squarer quads where the base triangles are uneven (mech-holes-shark after
          smoothing: mean corner deviation 14.3 -> 11.2 degrees), but on fandisk some quads the
          smoothing cannot untangle, on the hex nut less square ones (6.1 -> 7.2), and on smooth
          models no gain. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ShortEdgeRatio" command="SetShortEdgeRatio"
        number_of_elements="1" default_values="0.15">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Without AdaptiveResolution: edges of the base triangulation shorter than this fraction
          of its mean edge length (on average over the edges that paired quads tie together) get
          fewer quad edges, Resolution times the square root of their length over that fraction
          (at least 1, or 2 around an unpaired triangle); the others get Resolution. Slivers of
          T between base vertices close together would otherwise get as many quads as a large
          triangle, all degenerate. 0: Resolution on every edge (the paper's). Default 0.15.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMQuadMeshSmoothing" class="vtkQuadMeshSmoothing"
      label="Quad Mesh Smoothing">
      <Documentation short_help="Stage 4: smooths the quads on the surface without folding them."
        long_help="Moves quad points toward their neighbours' average and their quads' nearest rectangles, and back onto the surface, curve points along their curves.">
        Sites and curve ends stay; a move that would fold a quad, or leave the surface farther than
        Max Surface Distance from the quads, is shortened or dropped, and quads that far from the
        surface are pulled towards it. Every Solve Interval sweeps one heads for the averaging's
        fixed point, solved at once; folded quads are untangled before and after the sweeps, then
        Corner Sweeps move the points toward square corners directly, and last, Unfold Sweeps
        unfold quads folded over a ridge (which the scaled Jacobian need not see). Output: the quads
        with their points moved, every array kept, and field data SmoothingIterations (fewer than
        Number Of Iterations when converged), SmoothingMeanMove (the last cycle's mean move per
        sweep, relative to the mean edge), CornerSweeps, RejectedMoves, CollapsedFolds and
        TurnedEdges (see Collapse Folds), CoarseToFineSplit, InvertedQuads (inverted or flat: a worst corner's
        scaled Jacobian of 1e-6 or less) and, after a split, UncoveredSamples
        (surface vertices farther than Max Surface Distance from the quads).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The quads of the Quad Template Arrangement filter.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The input surface, which the points stay on (polygons and strips split into triangles).</Documentation>
      </InputProperty>
      <InputProperty name="Features" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The features the quads were made for, whose curves points slide on.</Documentation>
      </InputProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations"
        number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Most sweeps over the points (fewer once they converge, see ConvergenceTolerance).
          Default 60.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelaxationFactor" command="SetRelaxationFactor"
        number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>Fraction of the way to the target per sweep. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxSurfaceDistance" command="SetMaxSurfaceDistance"
        number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          No move may leave a vertex of the input surface farther from the quads than this
          fraction of the bounding-box diagonal (or than before smoothing, if farther), so the
          mesh keeps covering tips and ridges. 0 turns the limit off. Default 0.01.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RectangleWeight" command="SetRectangleWeight"
        number_of_elements="1" default_values="0.95">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          How much each point heads for its places in its quads' nearest rectangles (square
          corners, any side ratio) rather than for its neighbours' average (even edges). 0 is the
          plain averaging; 1 leaves edges uneven. Default 0.95.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SolveInterval" command="SetSolveInterval"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Every this many sweeps (from the first), one sweep heads for the averaging's fixed point,
          solved at once in the free points' tangent planes (local sweeps are slow on long waves).
          0: never. Default 2.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UntangleSweeps" command="SetUntangleSweeps"
        number_of_elements="1" default_values="10" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation>
          Sweeps of untangling for the points of folded or nearly folded quads before the
          averaging, and of poor quads (see Poor Quad Jacobian) after it. Default 10.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CornerSweeps" command="SetCornerSweeps"
        number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Corner sweeps, after the fold repair (and before the unfolding): every point of valid quads steps toward the
          least sum of (smoothed) absolute differences from 90 degrees of the corners it shapes, kept where that sum
          falls, nothing folds, the surface stays covered and no quad drops below a worst scaled
          Jacobian of 0.3 (or lower, where it is below already). All run unless one moves nothing.
          With Coarse To Fine Split above 1, on the coarse mesh (Split Corner Sweeps on the split
          one). 0: none. Default 20.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FoldRepairSweeps" command="SetFoldRepairSweeps"
        number_of_elements="1" default_values="100" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          At most this many sweeps of the joint repair of folds the untangling leaves: the free
          points within three rings of a fold climb together the sum of their quads' worst
          corners; then as many of the same around the quads still below the Jacobian floor
          (JacobianFloor). 0: none. Default 100.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UnfoldSweeps" command="SetUnfoldSweeps"
        number_of_elements="1" default_values="30" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          At most this many sweeps, after the corner sweeps, of short moves of the free points of quads folded over a
          ridge (bent more than 90 degrees whichever diagonal splits them, cell data Bend of Quad
          Mesh Quality; the scaled Jacobian need not see them), each to the least bend beyond 90
          of its quads, none brought below a worst scaled Jacobian of 0.1 (or below where it is,
          if lower) and the surface kept covered. With CoarseToFineSplit, on the split mesh only.
          0: none. Default 30.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PoorQuadJacobian" command="SetPoorQuadJacobian"
        number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="1"/>
        <Documentation>
          After the averaging, the free points of quads whose worst corner's scaled Jacobian is
          below this go to the Chebyshev centre of their quads' corners where that betters their
          worst quad (before it, only points of folded or nearly folded quads, below 0.05, are
          moved). Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SizeCompensation" command="SetSizeCompensation"
        number_of_elements="1" default_values="0.75" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>
          Each quad's pull toward its rectangle is weighted by (mean quad area / its area) to this
          power, within [1/4, 4]: the pull grows with a quad's area, and without the weight the
          smoothing gives up small quads' shapes (narrow patches, around extraordinary points)
          for large ones'. Default 0.75; 0 weighs every quad alike.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CoarseToFineSplit" command="SetCoarseToFineSplit"
        number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="8"/>
        <Documentation>
          Coarse to fine: above 1, the input is smoothed, every quad is split into this many by
          this many (new points placed in their quad, then onto the surface or their curve), and
          the split mesh is smoothed again (Split Iterations sweeps at most). Feed it stage 3's
          mesh at a correspondingly coarser resolution: the result has the quads of the finer one,
          faster and squarer on large meshes (140K quads: stage 4 19 -> 6.1 s, 5.0 -> 3.9 degrees
          from square at 4). A coarse mesh cannot hold thin parts of the surface, which the split
          one then misses too, and a split coarse quad can fold where the smoothing cannot open it
          (3 inverted quads in that case; Collapse Folds removes such darts, leaving slivers): for
          large, finely sampled meshes, where the remesher chooses it. Default 1 (no split).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitIterations" command="SetSplitIterations"
        number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          With Coarse To Fine Split above 1: most averaging sweeps over the split mesh (the coarse
          sweeps did the far moves). Default 5.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitCornerSweeps" command="SetSplitCornerSweeps"
        number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          With Coarse To Fine Split above 1: corner sweeps over the split mesh, and in the
          collapse passes after it (Corner Sweeps is then the coarse mesh's). Each costs the
          split's square times a coarse one: on the 288K-vertex benchmark case, Split Iterations
          and Split Corner Sweeps 5 and 10 rather than 10 and 20 took stage 4 from 11.7 to 7.9 s,
          and the mean corner deviation from 1.85 to 2.03 degrees. Default 10.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CollapseFolds" command="SetCollapseFolds"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Collapse the folds no smoothing move opens (a dart of points pinned by the quads around
          it) along a diagonal, merging its ends (a free interior end into a site, curve or
          boundary point, which stays; never two of those), and smooth again without
          averaging sweeps, three times at most, a pass kept only if it leaves fewer folds: one
          point and one quad fewer per collapse, three extraordinary points more, the Euler
          characteristic kept. Where a collapse beside a curve leaves a curve point with one quad
          on that side (its corner straight), the edge between that quad and its neighbour is
          turned so the point has two.
          The counts are in field data CollapsedFolds and TurnedEdges. Default on; off leaves such
          folds.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="JacobianFloor" command="SetJacobianFloor"
        number_of_elements="1" default_values="0.02" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.5"/>
        <Documentation>
          An averaging move may not bring a quad's worst corner's scaled Jacobian below this,
          unless the quad is below it already (then the move may not make it worse): no quad is
          squeezed into a sliver. Default 0.02; 0 refuses folds only.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinEdgeRatio" command="SetMinEdgeRatio"
        number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>
          No averaging move or corner step may bring a quad's shortest side below this fraction
          of its longest, unless the quad is below it already (then it may not get thinner):
          corner angles cannot see a quad squeezed into a strip, and without it the corner sweeps
          squeeze rows of quads together. The points of poor quads, and those pulled to cover the
          surface, are held only to 1:1000, which no move passes (but one opening a fold).
          Default 0.1; 0 leaves only the 1:1000.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" command="SetConvergenceTolerance"
        number_of_elements="1" default_values="0.0075" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Stop when the points' mean move per sweep over a cycle of Solve Interval sweeps (the
          solved one and the local ones after it) falls below this fraction of the mean edge
          length. Default 0.0075.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SnapTolerance" command="SetSnapTolerance"
        number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          As for the other stages: how far feature points given by position may lie from the
          surface, relative to its bounding-box diagonal. Default 0.01.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads for the sweeps (blocks of points that share no quad move at once) and the solves. 0: every core (ParaView's own VTK runs its loops on one thread
          unless started with VTK_SMP_BACKEND_IN_USE set; these loops then use std::thread's
          backend, for their own time only); 1: one thread; N: N threads. The output is the same
          for every choice. Default 0.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMQuadMeshQuality" class="vtkQuadMeshQuality" label="Quad Mesh Quality">
      <Documentation short_help="Measures a quad mesh: scaled Jacobian, angles, valences, distances."
        long_help="Per-quad scaled Jacobian and corner angles (vtkMeshQuality), point valences, and the project's statistics as field data.">
        Cell data ScaledJacobian, MinAngle, MaxAngle, EdgeRatio (longest side over shortest),
        Bend (degrees between the normals of the quad's two triangles, for the diagonal that
        bends it less); point data Valence; field data MinScaledJacobian, MeanScaledJacobian,
        ScaledJacobianBelow03, ScaledJacobianBelow0, Min/MaxCornerAngle, MaxEdgeRatio,
        EdgeRatioAbove10 (quads ten times longer than wide, which angles do not see), MaxBend,
        FoldedOverQuads (bent over 90 degrees: folded over a thin ridge, which the scaled Jacobian
        need not see),
        Mean/P95/MaxCornerDeviation (degrees from 90),
        ExtraordinaryVertexCount, IrregularBoundaryVertexCount, ValenceHistogram, and with the
        surface RelativeHausdorffDistance, with the features RelativeFeatureAlignmentError.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The quad mesh.</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional: the input surface, for the two-sided Hausdorff distance.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <InputProperty name="Features" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>Optional (with the surface): the features, for the alignment error.</Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <DoubleVectorProperty name="SnapTolerance" command="SetSnapTolerance"
        number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          How far a feature point given by its position may lie from the surface, as a fraction of
          the surface's bounding-box diagonal: the meshing filters' Snap Tolerance, so that the
          features snap to the same vertices here. Default 0.01.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="TQMTemplateQuadRemesher" class="vtkTemplateQuadRemesher"
      label="Template Quad Remesher" base_proxygroup="tqm_base"
      base_proxyname="TQMSurfaceFeaturesBase">
      <Documentation short_help="The whole method: a triangle surface and features in, quads out."
        long_help="Runs the four stages with their parameters and outputs the smoothed all-quad mesh.">
        Use the stage filters to look at intermediate results. Output: the quads with the arrays of
        the Quad Template Arrangement filter, the smoothing's field data and Resolution (the one
        used).
      </Documentation>
      <IntVectorProperty name="AutoInsertSites" command="SetAutoInsertSites"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Stage 2: insert sites until T is valid. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxRounds" command="SetMaxRounds" number_of_elements="1"
        default_values="40" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1000"/>
        <Documentation>Stage 2: rounds of site insertion. Default 40.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaxRefinements" command="SetMaxRefinements"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="4"/>
        <Documentation>Stage 2: 1-to-4 refinements allowed. Default 2.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxPatchAreaRatio" command="SetMaxPatchAreaRatio"
        number_of_elements="1" default_values="4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="100"/>
        <Documentation>Stage 2: patches larger than this times the median get a site. Default 4.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FlipAngle" command="SetFlipAngle"
        number_of_elements="1" default_values="150" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="90" max="360"/>
        <Documentation>
          Stage 2: patch corners wider than this many degrees, next to curves or the boundary, are
          split by edge flips of T where that clearly narrows them; 360: off. Default 150.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
        default_values="0">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Documentation>
          Stage 3: quad edges per edge of T; 0 (default) chooses it so that the output has about
          half the input's vertices.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MatchingMode" command="SetMatchingMode" number_of_elements="1"
        default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Maximum Cardinality"/>
          <Entry value="1" text="Maximum Weight"/>
          <Entry value="2" text="Maximum Weight of Maximum Cardinality"/>
        </EnumerationDomain>
        <Documentation>Stage 3: how triangles are paired. Default the last.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Mu" command="SetMu" number_of_elements="1" default_values="0.8"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Stage 3: orthogonality against planarity. Default 0.8.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Lambda" command="SetLambda" number_of_elements="1"
        default_values="10" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.001" max="1000"/>
        <Documentation>Stage 3: sharpness of the pairing weight. Default 10.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConvexPairsOnly" command="SetConvexPairsOnly"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Stage 3: never pair into a (nearly) non-convex quad. Default on.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RemoveDoublets" command="SetRemoveDoublets"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Stage 3: remove every doublet (an interior point with two quads): merge its quads, or
          rotate an edge where the point is a user's feature or on a curve. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdaptiveResolution" command="SetAdaptiveResolution"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Stage 3: quad edges by the base edges' lengths instead of Resolution on every edge.
          Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ShortEdgeRatio" command="SetShortEdgeRatio"
        number_of_elements="1" default_values="0.15" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Stage 3, without AdaptiveResolution: base edges shorter than this fraction of the mean
          get fewer quad edges than Resolution; 0: Resolution on every edge. Default 0.15.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfIterations" command="SetNumberOfIterations"
        number_of_elements="1" default_values="60">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Stage 4: most smoothing sweeps (fewer once converged, see Convergence Tolerance).
          Default 60.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CoarseToFineSplit" command="SetCoarseToFineSplit"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>
          Coarse to fine: above 1, stage 3 lays its templates at Resolution divided by this (which
          must divide it), and stage 4 smooths them, splits every quad into this many by this
          many and smooths again: faster and squarer on large, finely sampled meshes; thin parts a
          coarse mesh cannot hold are missed. 1: off. Default 0 (automatic): 4 from a resolution
          of 32, 2 from 24, off below and with Adaptive Resolution (an automatic resolution moves
          by 2 to fit); should the split leave a fold or a surface vertex farther than Max Surface
          Distance from the quads, the templates are laid at the full resolution, and kept where
          they fold fewer quads, or as many where the split left the surface uncovered.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitIterations" command="SetSplitIterations"
        number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Stage 4, with Coarse To Fine Split above 1: most averaging sweeps after the split.
          Default 5.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitCornerSweeps" command="SetSplitCornerSweeps"
        number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Stage 4, with Coarse To Fine Split above 1: corner sweeps after the split (see Quad Mesh
          Smoothing). Default 10.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CollapseFolds" command="SetCollapseFolds"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Stage 4: collapse the folds no smoothing move opens, merging the ends of a diagonal
          (see Quad Mesh Smoothing). Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" command="SetConvergenceTolerance"
        number_of_elements="1" default_values="0.0075" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Stage 4: stop when the points' mean move per sweep over a cycle of sweeps (a solved one
          and the local one after it) falls below this fraction of the mean edge length; 0 runs
          every sweep. Default 0.0075.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RelaxationFactor" command="SetRelaxationFactor"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1"/>
        <Documentation>Stage 4: fraction of the way per sweep. Default 1.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RectangleWeight" command="SetRectangleWeight"
        number_of_elements="1" default_values="0.95" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Stage 4: pull of the quads' nearest rectangles (square corners) against that of the
          neighbours' average (even edges). Default 0.95.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinEdgeRatio" command="SetMinEdgeRatio"
        number_of_elements="1" default_values="0.1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>
          Stage 4: the least ratio of a quad's shortest side to its longest that a move may
          bring it to (see Quad Mesh Smoothing). Default 0.1; 0 leaves only the 1:1000 no move
          passes.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CornerSweeps" command="SetCornerSweeps"
        number_of_elements="1" default_values="20" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000"/>
        <Documentation>
          Stage 4: corner sweeps after the fold repair, every point of valid quads stepping toward
          square corners directly (see Quad Mesh Smoothing; with a coarse-to-fine split, before
          it). 0: none. Default 20.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxSurfaceDistance" command="SetMaxSurfaceDistance"
        number_of_elements="1" default_values="0.01" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>
          Stage 4: how far (relative to the bounding-box diagonal) smoothing may leave the
          surface's vertices from the quads. 0: no limit. Default 0.01.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1024"/>
        <Documentation>
          Threads for stages 2 and 4 (the patch layout; the sweeps and solves). 0: every core (ParaView's own VTK runs its loops on one thread
          unless started with VTK_SMP_BACKEND_IN_USE set; these loops then use std::thread's
          backend, for their own time only); 1: one thread; N: N threads. The output is the same
          for every choice. Default 0.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Quad Meshing"/>
        <RepresentationType view="RenderView" type="Surface With Edges"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
