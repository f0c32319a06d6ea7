<ServerManagerConfiguration>
  <!--
    TensorScope N-RoSy field design on surfaces (thesis 3.3-3.4): relaxation,
    curvature tensor, topology editing, geometry-aware fields, and the
    applications of 3.5 (hatching, remeshing lines). One proxy per
    VTK class of Filters/NRoSyDesign; every property mirrors a Set method
    with the class' default.
  -->
  <ProxyGroup name="filters">
    <!-- ================================================================ -->
    <SourceProxy name="NRoSyRelaxation" class="vtkNRoSyRelaxation" label="N-RoSy Relaxation">
      <Documentation short_help="Smooth N-RoSy field on a surface from constraints: discrete Laplace equation with parallel transport (eq. 3.15-3.16)."
                     long_help="Direction constraints from point arrays ConstraintMask / ConstraintVectors (optional ConstraintWeight: soft), first-order singular elements around triangles; global or local relaxation.">
        Solves the discrete Laplace equation on the representation
        vectors with the transport rotation by N times the edge angle
        (eq. 3.15-3.16): symmetrised mean-value weights and sparse
        Cholesky (LDLT) by default, or eq. 3.15 with BiCGSTAB. Hard
        constraints are reproduced exactly. Output point array RoSyField
        (member vectors) and field data RoSyOrder.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="3" optional="1" />
        <Documentation>
          A vtkPolyData surface of triangles with the constraint arrays.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectConstraintVectors"
                            label="Constraint Vectors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          3-component point array of constraint vectors (default
          ConstraintVectors): a member of the constrained N-RoSy at every
          vertex where ConstraintMask is non-zero.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Order N of the field. Default 4.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Solver" command="SetSolver"
                         number_of_elements="1" default_values="4">
        <EnumerationDomain name="enum">
          <Entry value="4" text="Automatic" />
          <Entry value="0" text="LDLT" />
          <Entry value="1" text="BiCGSTAB" />
          <Entry value="2" text="Conjugate gradients" />
          <Entry value="3" text="Multigrid" />
        </EnumerationDomain>
        <Documentation>
          Automatic (default): LDLT up to 2e4 unknowns, Multigrid above.
          LDLT: Dirichlet energy, sparse Cholesky, exact.
          BiCGSTAB: eq. 3.15 literally (row-normalised mean-value weights).
          Conjugate gradients: the LDLT system iteratively, diagonal preconditioner.
          Multigrid: the LDLT system by conjugate gradients preconditioned by a
          smoothed-aggregation V-cycle (residual Tolerance); 2.5-4x faster
          than LDLT from 5.6e4 unknowns on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Weights" command="SetWeights"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean value" />
          <Entry value="1" text="Cotangent" />
        </EnumerationDomain>
        <Documentation>
          Edge weights: mean-value coordinates (default, the thesis) or
          cotangent weights (clamped positive).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance"
                            number_of_elements="1" default_values="1e-10">
        <Documentation>
          Relative residual of BiCGSTAB and conjugate gradients. Default 1e-10.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NormalizeOutput" command="SetNormalizeOutput"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Unit-length output vectors (default off: length = strength |w|).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="LocalRelaxation" command="SetLocalRelaxation"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Relax only the vertices where RegionArrayName is non-zero; the
          input field (point array RoSyField) is kept elsewhere. Default off.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="ConstraintMaskArrayName" command="SetConstraintMaskArrayName"
                            number_of_elements="1" default_values="ConstraintMask">
        <Documentation>
          Point array marking constrained vertices (non-zero). Default ConstraintMask.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ConstraintWeightArrayName" command="SetConstraintWeightArrayName"
                            number_of_elements="1" default_values="ConstraintWeight">
        <Documentation>
          Optional point array: weight greater than 0 makes a constraint soft. Default ConstraintWeight.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="RegionArrayName" command="SetRegionArrayName"
                            number_of_elements="1" default_values="RelaxationRegion">
        <Documentation>
          Point array of the local relaxation region. Default RelaxationRegion.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName"
                            number_of_elements="1" default_values="RoSyField">
        <Documentation>
          Name of the output point array. Default RoSyField.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SingularElements" command="AddSingularElementValues"
                            clean_command="RemoveAllSingularElements"
                            repeat_command="1"
                            number_of_elements_per_command="3"
                            use_index="0"
                            number_of_elements="0">
        <Documentation>
          Singular elements, three numbers each: triangle id, order (+1
          or -1), phase in radians. Default none.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="CurvatureTensor" class="vtkCurvatureTensor" label="Curvature Tensor">
      <Documentation short_help="Curvature tensor of a triangle mesh (Meyer et al.), principal curvatures and directions, (rho, phi, theta) of eq. 3.17 and the classification of Fig. 3.9."
                     long_help="Optional 2-RoSy of principal directions or 4-RoSy cross field, optionally smoothed.">
        Point arrays CurvatureTensor, PrincipalCurvatures, Maximum/MinimumDirection,
        MeanCurvature, GaussCurvature, Rho, Phi, Theta, SurfaceClass
        (0 planar, 1 elliptic, 2 hyperbolic, 3 cylindrical); with
        OutputRoSyOrder 2 or 4 also RoSyField.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          A vtkPolyData surface of triangles.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="PlanarThreshold" command="SetPlanarThreshold"
                            number_of_elements="1" default_values="0">
        <Documentation>
          delta of Fig. 3.9: rho below it is planar. Default 0: 0.1 / bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TensorSmoothing" command="SetTensorSmoothing"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Area-weighted one-ring smoothing passes over the curvature tensors (the traceless part transported with the connection); every output comes from the smoothed tensors. Default 0: the per-vertex tensors of Meyer et al.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputRoSyOrder" command="SetOutputRoSyOrder"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="2" text="2-RoSy (principal lines)" />
          <Entry value="4" text="4-RoSy (cross field)" />
        </EnumerationDomain>
        <Documentation>
          N-RoSy of the principal directions to output. Default none.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothRoSyField" command="SetSmoothRoSyField"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Smooth the principal N-RoSy globally by relaxation with soft constraints weighted by anisotropy. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingWeight" command="SetSmoothingWeight"
                            number_of_elements="1" default_values="0.1">
        <Documentation>
          Soft-constraint weight of the smoothing. Default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="NRoSyTopologyEditor" class="vtkNRoSyTopologyEditor" label="N-RoSy Topology Editor">
      <Documentation short_help="Cancel a +1/N, -1/N singularity pair or move a singularity (thesis 3.3.2)."
                     long_help="Local re-solve in a region around the pair (by default the Conley isolating block of the flow, else rings around the path), verified with the exact singularity extraction; failed edits leave the field unchanged.">
        Field data EditSucceeded, EditMessage, EditRegionTriangles, EditRegionUsed, EditRegionName.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3" />
        <Documentation>
          A triangle surface with an N-RoSy field (3-component point array of member vectors).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The field to edit (member vectors).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Operation" command="SetOperation"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Cancel pair" />
          <Entry value="1" text="Move" />
        </EnumerationDomain>
        <Documentation>
          Cancel a pair (default) or move one singularity to Target.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N; 0 (default) takes field data RoSyOrder.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SingularityIds" command="SetSingularityIds"
                         number_of_elements="2" default_values="0 1">
        <Documentation>
          Ids of the singularities (order of N-RoSy Singularities' output). Default 0 1.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SelectByPosition" command="SetSelectByPosition"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Choose the singularities nearest to PositionA / PositionB instead of by id. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PositionA" command="SetPositionA"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>
          Position selecting the first singularity. Default 0 0 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PositionB" command="SetPositionB"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>
          Position selecting the second singularity. Default 0 0 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Target" command="SetTarget"
                            number_of_elements="3" default_values="0 0 0">
        <Documentation>
          Target point of a move. Default 0 0 0.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Region" command="SetRegion"
                         number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Conley, then rings" />
          <Entry value="1" text="Conley" />
          <Entry value="2" text="Rings" />
        </EnumerationDomain>
        <Documentation>
          Edit region. Conley: the isolating block of thesis 3.3.2, the forward flow region of the +1/N member
          (turned into a source) intersected with the backward flow region of the other member (or of the target),
          used only when it holds the pair and no other singularity. Rings: rings of triangles around the shortest
          path. Default: Conley, falling back to the rings. Field data EditRegionUsed / EditRegionName say which
          region was used.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConleyMinimumNeighbourhood" command="SetConleyMinimumNeighbourhood"
                         number_of_elements="1" default_values="1">
        <Documentation>
          Smallest neighbourhood (rings around each triangle) the Conley flow regions start from. Default 1.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ConleyMaximumNeighbourhood" command="SetConleyMaximumNeighbourhood"
                         number_of_elements="1" default_values="8">
        <Documentation>
          Largest neighbourhood, tried first (larger blocks give smoother fields). Default 8.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumRings" command="SetMinimumRings"
                         number_of_elements="1" default_values="1">
        <Documentation>
          Smallest region: rings of triangles around the path. Default 1.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumRings" command="SetMaximumRings"
                         number_of_elements="1" default_values="8">
        <Documentation>
          Largest region tried. Default 8.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="GeometryAwareNRoSy" class="vtkGeometryAwareNRoSy" label="Geometry-Aware N-RoSy">
      <Documentation short_help="Automatic curvature-aligned N-RoSy field with singularity clustering (thesis 3.4)."
                     long_help="Constraints from strongly curved cylindrical regions, K-bar connection, singularity graph edge collapses below d_sing, local re-solve.">
        Point arrays RoSyField, InitialRoSyField, ConstraintMask,
        ConstraintVectors, RelaxationRegion; field data RoSyOrder,
        InitialSingularities, FinalSingularities, Collapses,
        SingularityDistance, MinimumSingularityDistance, UsedGlobalSolve.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          A closed, connected triangle surface.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="64" />
        <Documentation>
          Order N (4 and 6 in the thesis). Default 4.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StrongAreaFraction" command="SetStrongAreaFraction"
                            number_of_elements="1" default_values="0.35">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Fraction of the area (largest rho) labelled strongly curved. Default 0.35.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SingularityDistance" command="SetSingularityDistance"
                            number_of_elements="1" default_values="0">
        <Documentation>
          d_sing: singularity-graph edges shorter than this are collapsed. Default 0: 0.1 x bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CurvatureSmoothing" command="SetCurvatureSmoothing"
                         number_of_elements="1" default_values="10">
        <Documentation>
          Diffusion steps of the initial smoothed Gauss curvature K-bar. Default 10.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CurvatureTensorSmoothing" command="SetCurvatureTensorSmoothing"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Area-weighted one-ring passes over the per-vertex curvature tensors before the strongly curved cylindrical vertices and their constraint directions are taken (0: the raw tensors of Meyer et al., noisy on coarse meshes, where neighbouring constraints that disagree make opposite singularity pairs). Field data RawMeanDeviation gives the deviation from the raw principal directions. Default 2.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CancelClosePairs" command="SetCancelClosePairs"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Cancel remaining +-1/N pairs closer than d_sing with the topology editor (slow). Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumRounds" command="SetMaximumRounds"
                         number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>
          Rounds of clustering the field's singularities, collapsing the singularity graph and re-solving locally, until no two are closer than d_sing. Default 10.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AlignmentWeight" command="SetAlignmentWeight"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Weight of the soft directional constraints of the alignment re-solve of the region (step 6: lowered around the singularities that break the layout; 0: no such solve). Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AlignmentIterations" command="SetAlignmentIterations"
                         number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Solves of the adaptive alignment: each one quarters the constraint weights around the singularities that made a tight pair or a pair closer than d_sing (0: only a uniform weight, halved until the singularities stay). Default 100.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AlignmentRelease" command="SetAlignmentRelease"
                            number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Radius, in units of d_sing (at least 2 mean edge lengths), around an offending singularity within which the adaptive alignment lowers the constraint weights. Default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConeFallback" command="SetConeFallback"
                            number_of_elements="1" default_values="2.5">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          When two singularities stay closer than d_sing, run the clustering and alignment again with the triangles whose holonomy times N exceeds this angle (radians) kept as cones in K-bar (0: no retry). Default 2.5.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GlobalFallback" command="SetGlobalFallback"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Re-solve the whole surface (soft constraints) when the rounds miss the distance criterion. Default off.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothOppositePairs" command="SetSmoothOppositePairs"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Cancel opposite +-1/N singular triangles closer than 2.5 mean edge lengths (swarms inside the clusters) by Laplacian smoothing (under the holonomy diffused by PairSmoothingHolonomy steps) in small regions around them; a region is kept only when it cancels, the clusters stay fewer than the initial singularities and no closer than d_sing (or than before), and the alignment stays within PairSmoothingDeviation. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PairSmoothingRings" command="SetPairSmoothingRings"
                         number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Largest region of SmoothOppositePairs, in vertex rings around the corners of the paired triangles (tried from 0 up). Default 4.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PairSmoothingDeviation" command="SetPairSmoothingDeviation"
                            number_of_elements="1" default_values="4">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Degrees by which SmoothOppositePairs may raise the mean deviation from the constraint directions (it releases the constraints inside its regions). Default 4.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PairSmoothingHolonomy" command="SetPairSmoothingHolonomy"
                         number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          The connection SmoothOppositePairs and the swarm collapse smooth under: the true triangle holonomies diffused by this many sum-preserving steps (a smooth field under the true transport is itself singular at triangles of large discrete holonomy). 0: the true transport. Singularities are always measured with the true transport. Default 3.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PairSmoothingCascade" command="SetPairSmoothingCascade"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          After the swarm collapse, run SmoothOppositePairs once more under the holonomy diffused by 10, 5, 2, 1 and 0 steps in turn, within what is left of the deviation budget. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SwarmAccumulate" command="SetSwarmAccumulate"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Where opposite pairs are left, run the swarm collapse and the cascade a second time, keeping in each swarm iteration every region that passes (each on the field the earlier ones left) instead of the first, and keep the result with fewer pairs (about twice the time where pairs are left). Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PeriodJumpCancellation" command="SetPeriodJumpCancellation"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Last, cancel the opposite pairs still left on the representation angles: a period jump moved along the dual path between the pair's two triangles, the angles relaxed around that path (up to PeriodJumpRings vertex rings; the constraints soft, then released) with the rest of the field fixed; an edit is kept only with exactly the intended singularities (the pair gone, every other one in place), fewer pairs, and the clusters, their distance and the deviation budget kept. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PeriodJumpRings" command="SetPeriodJumpRings"
                         number_of_elements="1" default_values="5">
        <IntRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Largest region of PeriodJumpCancellation, in vertex rings around the dual path between the pair. Default 5.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SwarmRounds" command="SetSwarmRounds"
                         number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Iterations of the swarm collapse after SmoothOppositePairs: the pairs it refused (their cancellation shows same-sign singularities closer than d_sing) are cancelled anyway, those singularities are collapsed and re-solved as in the clustering rounds, and the smoothing runs again; an iteration is kept only when it leaves fewer opposite pairs, the clusters stay fewer than the initial singularities and no closer than d_sing, and the alignment stays within PairSmoothingDeviation and below SwarmDeviation (0: off). Default 3.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SwarmDeviation" command="SetSwarmDeviation"
                            number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The swarm collapse keeps an iteration only while the mean deviation from the constraint directions stays below this many degrees. Default 10.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SpreadDiskZeros" command="SetSpreadDiskZeros"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Realise a merged singularity of order |k| >= 3 as |k| same-sign first-order zeros on a spiral in a disk one ring wider, instead of the sampled singular element whose inner rings alias into zeros of both signs. Default off: on the shared meshes it moves the opposite pairs around rather than removing them (cow N=6 fewer, cow N=4 misses the alignment criterion).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================ -->
    <SourceProxy name="NRoSyHatching" class="vtkNRoSyHatching" label="N-RoSy Hatching">
      <Documentation short_help="Pen-and-ink hatch strokes guided by a 4-RoSy or 2-RoSy field (thesis 3.5.1)."
                     long_help="Evenly spaced streamlines of one family where the Lambert tone is below WhiteThreshold, spacing growing with the tone; cross hatches of the other family where the tone is below CrossThreshold.">
        Output polylines with cell data Family (0 hatch, 1 cross hatch)
        and MeanTone, point data Tone. Show them as black lines over the
        surface (white, lit from LightDirection).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3" />
        <Documentation>
          A triangle surface with a 2-RoSy or 4-RoSy field, e.g. the cross field of Curvature Tensor.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The N-RoSy field (member vectors).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N (2 or 4); 0 (default) takes field data RoSyOrder.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="LightDirection" command="SetLightDirection"
                            number_of_elements="3" default_values="1 1 1">
        <Documentation>
          Direction towards the light of the tone. Default 1 1 1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Ambient" command="SetAmbient"
                            number_of_elements="1" default_values="0.1">
        <Documentation>
          Ambient part of the tone ambient + (1 - ambient) max(0, n.l). Default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSeparation" command="SetMinimumSeparation"
                            number_of_elements="1" default_values="0.01">
        <Documentation>
          Stroke spacing at tone 0, in bounding-box diagonals. Default 0.01.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSeparation" command="SetMaximumSeparation"
                            number_of_elements="1" default_values="0.04">
        <Documentation>
          Stroke spacing at tone WhiteThreshold, in bounding-box diagonals. Default 0.04.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WhiteThreshold" command="SetWhiteThreshold"
                            number_of_elements="1" default_values="0.9">
        <Documentation>
          No strokes where the tone is at least this. Default 0.9.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CrossThreshold" command="SetCrossThreshold"
                            number_of_elements="1" default_values="0.45">
        <Documentation>
          Cross hatches where the tone is below this. Default 0.45.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CrossHatching" command="SetCrossHatching"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Draw the cross hatches. Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TestDistanceRatio" command="SetTestDistanceRatio"
                            number_of_elements="1" default_values="0.5">
        <Documentation>
          Strokes stop at this fraction of the local spacing from parallel strokes. Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepLength" command="SetStepLength"
                            number_of_elements="1" default_values="0.25">
        <Documentation>
          Step length, in mean edge lengths. Default 0.25.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumLength" command="SetMaximumLength"
                            number_of_elements="1" default_values="1">
        <Documentation>
          Maximum length of each half stroke, in bounding-box diagonals. Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" command="SetMaximumNumberOfSteps"
                         number_of_elements="1" default_values="4000">
        <Documentation>
          Maximum number of steps of each half stroke. Default 4000.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>
    <!-- ================================================================ -->
    <SourceProxy name="NRoSyRemeshingLines" class="vtkNRoSyRemeshingLines" label="N-RoSy Remeshing Lines">
      <Documentation short_help="Evenly spaced streamlines of both families with the separatrices of every singularity: quad-dominant remeshing seeds (thesis 3.5.2, Fig. 3.4, 3.15)."
                     long_help="Separatrices first (each up to another singularity, a parallel line or the boundary), then evenly spaced lines of every family around them.">
        Output polylines with cell data Family, IsSeparatrix,
        SingularityId, StartEnd and EndEnd (0 singularity, 1 boundary,
        2 separation, 4 other); field data NumberOfSingularities,
        NumberOfSeparatrices.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="3" />
        <Documentation>
          A triangle surface with an N-RoSy field (N = 4 for quad remeshing).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The N-RoSy field (member vectors).
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N; 0 (default) takes field data RoSyOrder.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeparationDistance" command="SetSeparationDistance"
                            number_of_elements="1" default_values="0.03">
        <Documentation>
          Line separation d_sep, in bounding-box diagonals. Default 0.03.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TestDistanceRatio" command="SetTestDistanceRatio"
                            number_of_elements="1" default_values="0.5">
        <Documentation>
          Lines stop at this fraction of d_sep from parallel lines. Default 0.5.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="IncludeSeparatrices" command="SetIncludeSeparatrices"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Trace and keep the separatrices first. Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ReferenceDirection" command="SetReferenceDirection"
                            number_of_elements="3" default_values="1 0 0">
        <Documentation>
          Axis of the Family labels (family 0: the line direction closer to it at the seed). Default 1 0 0.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepLength" command="SetStepLength"
                            number_of_elements="1" default_values="0.25">
        <Documentation>
          Step length, in mean edge lengths. Default 0.25.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" command="SetMaximumNumberOfSteps"
                         number_of_elements="1" default_values="20000">
        <Documentation>
          Maximum number of steps of each half line and separatrix. Default 20000.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
