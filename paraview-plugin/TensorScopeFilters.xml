<ServerManagerConfiguration>
  <!--
    TensorScope filters: from flow to tensors (thesis 6.4.1), the tensor
    invariants used by the topology filters (thesis 2.2, 6.1) and the
    smoothing of noisy fields at a scale (6.4). One proxy per VTK class.
    Each accepts any vtkDataSet; composite inputs (multiblock,
    partitioned) are processed block by block by the pipeline.
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================ -->
    <SourceProxy name="RateOfStrainTensor" class="vtkRateOfStrainTensor"
                 label="Rate Of Strain Tensor">
      <Documentation short_help="Rate-of-strain tensor, vorticity and divergence of a velocity field."
                     long_help="Computes the rate-of-strain tensor S = (grad u + grad u^T) / 2 of a velocity field (thesis 6.4.1), optionally its deviator, the vorticity and the divergence.">
        Computes, from a 3-component velocity array u (point or cell data),
        the rate-of-strain tensor S = (grad u + (grad u)^T) / 2 of thesis
        section 6.4.1, the time rate of angular deformation, stored as a
        9-component row-major array (the active tensors of the output).
        Gradients are those of vtkGradientFilter (central differences in the
        interior of structured grids). Optionally the filter also outputs the
        deviator S - trace(S)/3 I, the vorticity vector curl u and the
        divergence div u = trace(S). The input array may instead be a general
        3x3 tensor (9 components) read as a velocity gradient, or a symmetric
        tensor (6 components XX, YY, ZZ, XY, YZ, XZ); the output is then its
        symmetric part. In parallel the filter asks for one extra ghost level
        so that gradients at piece boundaries equal those of a serial run.
        The input must be volumetric (a 3D grid or 3D cells) when the array
        is a velocity; empty inputs, missing arrays, other component counts
        and arrays missing everywhere are rejected with an error. Velocities
        with a NaN or Inf component are missing values: the tensors that
        need them are NaN (field data MissingValues, MissingTensors).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any-except-field"
                          number_of_components="3,6,9" />
        <Documentation>
          The data set holding the velocity (any vtkDataSet; composite data
          is processed block by block).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Vectors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Vectors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The velocity array u: a point or cell array with 3 components
          (default: the active point vectors). A 9-component array is read as
          the velocity gradient (row-major, G_ij = du_i/dx_j) and a
          6-component array as an already symmetric tensor (XX, YY, ZZ, XY,
          YZ, XZ); no differentiation happens then. The outputs have the
          association of this array.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ResultArrayName"
                            command="SetResultArrayName"
                            number_of_elements="1"
                            default_values="RateOfStrain">
        <Documentation>
          Name of the output rate-of-strain array S (9 components, row-major;
          default "RateOfStrain"). The deviator, when computed, is named
          "&lt;ResultArrayName&gt;Deviator".
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeDeviator"
                         command="SetComputeDeviator"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the deviator S - trace(S)/3 I, on which tensor topology
          is computed (thesis 2.2.1), as "&lt;ResultArrayName&gt;Deviator"
          (default off). For incompressible flow S is traceless already.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeVorticity"
                         command="SetComputeVorticity"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the vorticity vector curl u, the antisymmetric part of
          the velocity gradient, as "Vorticity" (default on).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeDivergence"
                         command="SetComputeDivergence"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the divergence div u = trace(S) as "Divergence" (default
          on); zero for an incompressible flow up to discretization error.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingWidth"
                            command="SetSmoothingWidth"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="64" />
        <Documentation>
          Analyse the flow at a scale (default 0: vtkGradientFilter's
          gradient). Above 0 the velocity gradient is that of the
          Gaussian-weighted least-squares linear fit around every point
          (first-order normalized convolution) of this standard deviation
          in cells (index units on image, rectilinear and structured grids;
          times the mean edge length of the cells on other data sets),
          truncated at 3 standard deviations. Exact for linear fields at
          walls and holes too; averages white noise over about
          (2 sqrt(pi) s)^3 samples. Needs a point-data velocity.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EstimateNoise"
                         command="SetEstimateNoise"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Estimate the velocity's white-noise level from the data (fourth
          differences on grids, quadratic-fit residuals elsewhere; a median,
          robust to features) and push it through the same gradient as a
          synthetic noise: field data VelocityNoise, NoiseFloor (the median
          spectral norm of the noise's rate-of-strain deviator, which the
          topology filters take as their noise floor) and TraceNoiseFloor
          (default on; a second gradient computation).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="TensorInvariants" class="vtkTensorInvariants"
                 label="Tensor Invariants">
      <Documentation short_help="Eigenvalues, eigenvectors and invariants of a symmetric tensor field."
                     long_help="Computes the eigen-decomposition of the symmetric part of a tensor field and its invariants: trace, magnitudes, mode (eq. 2.18), lune coordinates (6.1.1), tensor-type angle (eq. 5.1), discriminant (eq. 2.22) and linear/planar/neutral class (2.2.1).">
        Reads a tensor array (point or cell data; 9 components row-major as
        VTK stores tensors, or 6 components in ParaView's symmetric order XX,
        YY, ZZ, XY, YZ, XZ) and adds, for its symmetric part T:
        "Eigenvalues" (lambda1 &gt;= lambda2 &gt;= lambda3) and the unit
        "MajorEigenvector", "MediumEigenvector", "MinorEigenvector" (a
        right-handed frame); "Trace", "Magnitude" ||T|| and
        "DeviatorMagnitude"; "Mode", the skewness of the eigenvalues of
        eq. 2.18 (+1 linear degenerate, 0 neutral, -1 planar degenerate);
        "LuneRho", "LuneTheta", "LunePhi", the eigenvalue-manifold
        coordinates of section 6.1.1; "LPTypeAngle"
        t = 2 atan((lambda1 - lambda2) / (lambda2 - lambda3)) - pi/2 of
        eq. 5.1; "Discriminant" of the deviator, eq. 2.22, zero exactly at
        degenerate tensors; "DeviatorDeterminant", zero on the neutral
        surface; and "TensorClass" (0 neutral, 1 linear, 2 planar: the sign
        of the deviator's medium eigenvalue, section 2.2.1). The eigen-solver
        stays accurate at and near repeated eigenvalues, and the result does
        not depend on the number of threads. Empty inputs, missing arrays,
        other component counts and NaN/Inf values are rejected with an
        error.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="any-except-field"
                          number_of_components="6,9" />
        <Documentation>
          The data set holding the tensor field (any vtkDataSet; composite
          data is processed block by block).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputTensors"
                            label="Tensors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The tensor array: a point or cell array with 9 components
          (row-major) or 6 components (XX, YY, ZZ, XY, YZ, XZ); default the
          active point tensors, e.g. the RateOfStrain output of Rate Of
          Strain Tensor. Only its symmetric part is used. The outputs have
          the association of this array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ComputeEigenvectors"
                         command="SetComputeEigenvectors"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the three eigenvector arrays MajorEigenvector,
          MediumEigenvector and MinorEigenvector, unit vectors forming a
          right-handed frame (default on). The eigenvalues are always output.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeLuneCoordinates"
                         command="SetComputeLuneCoordinates"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the eigenvalue-manifold coordinates of thesis section 6.1.1
          (default on): LuneRho, the magnitude; LuneTheta, -1 linear
          degenerate, 0 neutral, +1 planar degenerate; LunePhi, -1 / +1
          isotropic contraction / expansion, 0 traceless.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NeutralTolerance"
                            command="SetNeutralTolerance"
                            number_of_elements="1"
                            default_values="1e-6">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Relative tolerance of the neutral class in TensorClass (default
          1e-6): a tensor is neutral when |(lambda1 - lambda2) - (lambda2 -
          lambda3)| &lt;= NeutralTolerance (lambda1 - lambda3); isotropic
          tensors are always neutral. Values are clamped to [0, 1].
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="TensorSmoothing" class="vtkTensorSmoothing"
                 label="Tensor Smoothing">
      <Documentation short_help="Gaussian smoothing of a point array: a tensor or vector field analysed at a scale."
                     long_help="Smooths a point array of any component count (tensors, velocities, scalars) with a truncated Gaussian by normalized convolution: missing values (NaN/Inf) and the outside of the domain carry no weight, so boundaries and holes are not pulled toward zero.">
        Measured flow data is noisy (thesis 6.4); this filter smooths one
        point array (9- or 6-component tensors, 3-component velocities,
        scalars: any component count) with a Gaussian of standard deviation
        s truncated at Cutoff s, so that the field can be analysed at that
        scale. The output is the input with the smoothed array in place of
        the original (same name, still the active tensors if it was; float
        stays float, other types become double); everything else passes
        through. The smoothing is a normalized convolution, u_i = sum w_ij
        m_j v_j / sum w_ij m_j with m_j = 0 for missing values (a tuple with
        a NaN or Inf component, or a hidden point) and 1 otherwise: holes
        are filled from their neighbours and boundaries are not pulled
        toward zero; a point with no valid value within the cutoff stays
        NaN. The field data MissingValues and UnfilledValues count the
        missing input tuples and the output tuples left NaN, SmoothingWidth
        holds s. On image data, rectilinear and structured grids s is
        StandardDeviation in cells (index units, whatever the spacing;
        2D grids are smoothed in 2D); on other data sets s is
        StandardDeviation times the mean edge length of the cells, with a
        ball of radius Cutoff s. In parallel the filter asks for ceil(Cutoff
        StandardDeviation) ghost levels on structured grids (2 ceil(Cutoff
        StandardDeviation) + 1 on others), so that every owned point equals
        the serial result. Empty inputs, a missing array, cell arrays and an
        array whose values are all missing are rejected with an error.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" />
        <Documentation>
          The data set holding the field (any vtkDataSet; composite data is
          processed block by block).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Array"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The point array to smooth, with any number of components (default:
          the active point tensors, e.g. RateOfStrain). It is replaced in the
          output by its smoothed version under the same name.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="StandardDeviation"
                            command="SetStandardDeviation"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Standard deviation s of the Gaussian (default 1): in cells (index
          units) on image data, rectilinear and structured grids; in mean
          cell edge lengths on other data sets. 0 passes the array through
          unchanged. Negative values are clamped to 0; the slider's range
          (0 to 10) is only a hint, larger values are accepted.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Cutoff"
                            command="SetCutoff"
                            number_of_elements="1"
                            default_values="3.0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Where the kernel ends, in standard deviations (default 3: the
          Gaussian's weight beyond is below 1 %). On grids the kernel is the
          box of half-width floor(Cutoff s) points along each axis, elsewhere
          the ball of radius Cutoff s. Clamped to [0, 10].
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="KeepUnsmoothed"
                         command="SetKeepUnsmoothed"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also keep the original array, as "&lt;name&gt;_Unsmoothed"
          (default off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeNoiseGain"
                         command="SetComputeNoiseGain"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the point array NoiseGain (default off): the factor
          sum_j (w_ij m_j)^2 / (sum_j w_ij m_j)^2 by which the smoothing
          multiplies the variance of uncorrelated noise at each point; about
          (1 / (2 sqrt(pi) s))^3 = 0.0225 in the interior of a 3D grid for
          s = 1, larger near boundaries and holes.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EstimateNoise"
                         command="SetEstimateNoise"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          For a tensor array: the noise floor of the smoothed tensors'
          deviator, field data NoiseFloor and TraceNoiseFloor, which the
          topology filters take as theirs: the tensors' white-noise level
          estimated from the input, and a synthetic white noise of that
          level smoothed the same way. An input NoiseFloor (e.g. from Rate Of
          Strain Tensor) is scaled by the smoothing's white-noise reduction
          instead (conservative). Default on.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="DegenerateCurves" class="vtkDegenerateCurves"
                 label="Degenerate Curves">
      <Documentation short_help="Degenerate curves of a 3D symmetric tensor field, classified linear/planar and wedge/trisector."
                     long_help="Extracts the curves where the deviator of a tensor field has a repeated eigenvalue (thesis 2.2.2, 6.2), classifies them (linear/planar, wedge/trisector, thesis 6.3 colors) and finds their transition points.">
        Extracts the degenerate curves of the deviator of a tensor field (a
        6- or 9-component point array): the curves where two eigenvalues are
        equal (thesis 2.2.2). The field is interpolated linearly on
        tetrahedra (other cells are split into tetrahedra first). Tetrahedra
        that provably hold no degenerate point are culled by the
        Bernstein-Bezier test of thesis 6.2 on the seven constraint
        functions of eq. 2.24; on the faces of the others the degenerate
        points are found by Newton's method and joined into whole curves.
        Output 0: the curves as polylines, with per point the tensor, trace,
        magnitude, non-degenerate eigenvector, tangent, strength,
        "LinearPlanar" (0 linear, 1 planar), "WedgeTrisector" (+1/-1),
        "Delta" and "DegenerateType" (thesis 6.3 colors: linear wedge green,
        linear trisector blue, planar wedge yellow, planar trisector red);
        per curve "CurveId", "Closed", "LinearPlanar", "Length",
        "NumberOfTransitionPoints", "MeanStrength" and "Winding" (eq. 5.3).
        Output 1: the transition points, where the wedge/trisector type
        changes along a curve. Output 2: the nearly isotropic
        (triple-degenerate) region, the tetrahedra with a vertex whose
        deviator magnitude is at most Triple Degenerate Threshold times the
        largest, where no curves are searched.
      </Documentation>
      <OutputPort name="Curves" index="0" />
      <OutputPort name="Transition Points" index="1" />
      <OutputPort name="Triple-Degenerate Region" index="2" />
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="6,9" />
        <Documentation>
          The data set holding the tensor field as point data (any
          vtkDataSet with 3D cells; composite data is processed block by
          block).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputTensors"
                            label="Tensors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The tensor point array (9 components row-major, or 6 components
          XX, YY, ZZ, XY, YZ, XZ); default the active point tensors, e.g. the
          RateOfStrain output of Rate Of Strain Tensor. Topology is computed
          on its deviator.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="MaximumSubdivisionLevel"
                         command="SetMaximumSubdivisionLevel"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="0" max="8" />
        <Documentation>
          Depth of the Bernstein-Bezier subdivision used to cull tetrahedra
          and to find initial guesses on faces (default 3). Deeper costs more
          and separates curves that pass close to each other.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TripleDegenerateThreshold"
                            command="SetTripleDegenerateThreshold"
                            number_of_elements="1"
                            default_values="0.001">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Tetrahedra with a vertex whose deviator magnitude is at most this
          fraction of the data's maximum are a triple-degenerate
          (near-isotropic) region: they are not searched for curves, counted
          in the field data "TripleDegenerateTetrahedra" and output on the
          third port (default 0.001).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumLength"
                            command="SetMinimumLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Curves shorter than this, in world units, are dropped (default 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumStrength"
                            command="SetMinimumStrength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Curves whose mean deviator magnitude is below this fraction of the
          data's maximum are dropped (default 0).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumGap"
                            command="SetMaximumGap"
                            number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Size, in cell sizes, of the repairs of the cell-wise extraction
          (default 2; 0 turns them all off). Branches of a curve found twice
          (in a face and beside it) are pruned: the longer of two branches
          between the same junctions when it lies within the gap of the
          other, and spurs to a free end no longer than the gap. A loop
          smaller than a cell that crosses one face twice (a two-point piece
          both tetrahedra beside the face found) is removed. Where a crossing
          was missed (nearly isotropic spots, non-generic placements) a curve
          breaks into pieces that end inside the domain; two such ends of the
          same linear/planar type, mutually closest and at most the gap
          apart, are joined. Pieces shorter than the gap with both ends
          inside are removed. Cell data JoinedGaps; field data JoinedGaps,
          RemovedFragments, RemovedDuplicateBranches, RemovedSpurs and
          DanglingEnds.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseFloor"
                            command="SetNoiseFloor"
                            number_of_elements="1"
                            default_values="-1">
        <Documentation>
          The typical spectral norm of the noise in the deviator, in
          eigenvalue units. Negative (default -1): the input's field data
          NoiseFloor (written by Rate Of Strain Tensor or Tensor Smoothing,
          which know the noise before it was differentiated or smoothed),
          else estimated from the tensors (white noise in their independent
          components). 0: an exact field. Field data NoiseFloor and
          NoiseFloorSource (0 estimated, 1 from the input, 2 this property)
          record what was used.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSignificance"
                            command="SetMinimumSignificance"
                            number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Curves whose significance is below this are dropped, with their
          transition points (default 3; 0 keeps every curve). A curve
          point's robustness (point data Robustness) is a lower bound of the
          perturbation, in eigenvalue units, that removes the curve there:
          the smallest half eigenvalue gap on a circle around it whose
          winding of the coalescing pair's eigenvector is nonzero (the
          curve's index, thesis 2.2.2 and eq. 5.3), over circles of up to
          Maximum Significance Radius cells. Significance (point and cell
          data) is robustness over the noise floor, a curve's the median of
          its points'. A curve of significance 3 cannot be removed by noise
          of the floor's size and moves under it by at most a third of its
          circle.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSignalToNoise"
                            command="SetMinimumSignalToNoise"
                            number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Tetrahedra with a vertex whose deviator magnitude is below this
          times the noise floor are not searched, like the nearly isotropic
          ones (default 3; 0 searches everywhere). Field data
          NoiseTetrahedra counts them, SearchThreshold holds the magnitude.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumSignificanceRadius"
                            command="SetMaximumSignificanceRadius"
                            number_of_elements="1"
                            default_values="4">
        <DoubleRangeDomain name="range" min="0.5" max="16" />
        <Documentation>
          The largest circle of the robustness, in cell sizes: radii 0.5, 1,
          2, 4, ... up to it (default 4). Circles leaving a box-shaped domain
          continue into its mirror image; on other domains they are not
          used. Distributed pieces ask for this many ghost levels and one
          more.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="DegenerateCurveTubes" class="vtkDegenerateCurveTubes"
                 label="Degenerate Curve Tubes">
      <Documentation short_help="Tubes along degenerate curves, colored by type, and spheres at transition points."
                     long_help="Renders the output of Degenerate Curves as tubes colored by the thesis 6.3 scheme, with transition points as larger white spheres.">
        Builds tubes around the curves of Degenerate Curves with an RGB
        point array "Colors" (linear wedge green, linear trisector blue,
        planar wedge yellow, planar trisector red, thesis 6.3) and, when the
        transition points are connected, white spheres at them. Show it with
        "Map Scalars" off to see the colors directly.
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
          The Curves output of Degenerate Curves.
        </Documentation>
      </InputProperty>
      <InputProperty name="TransitionPoints" port_index="1"
                     command="SetInputConnection" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional: the Transition Points output of Degenerate Curves.
        </Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TubeRadius"
                            command="SetTubeRadius"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Tube radius in world units; 0 (the default) means 0.004 of the
          curves' bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SphereRadiusFactor"
                            command="SetSphereRadiusFactor"
                            number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Radius of the transition-point spheres relative to the tube radius
          (default 3).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides"
                         command="SetNumberOfSides"
                         number_of_elements="1"
                         default_values="12">
        <IntRangeDomain name="range" min="3" max="256" />
        <Documentation>
          Number of sides of the tubes (default 12).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- vtkNeutralSurface -->
    <SourceProxy name="NeutralSurface" class="vtkNeutralSurface"
                 label="Neutral Surface">
      <Documentation short_help="Neutral surface of a 3D symmetric tensor field: where the deviator's medium eigenvalue is zero."
                     long_help="Extracts the surface separating the linear and planar regions of a tensor field: where det(deviator) = 0 (thesis 2.2.1, 6.1.1), crack-free, by Bernstein-Bezier culling and lattice marching tetrahedra on the exact cubic.">
        Extracts the neutral surface of a tensor field (a 6- or 9-component
        point array): where the medium eigenvalue of its deviator is zero,
        i.e. det(deviator) = 0 (thesis 2.2.1, 6.1.1). It separates the
        linear region (mode &gt; 0) from the planar one (mode &lt; 0). The
        field is interpolated linearly on tetrahedra (other cells are split
        first), where det(deviator) is a cubic: tetrahedra are culled by a
        Weyl bound and by the signs of the cubic's Bernstein-Bezier
        coefficients, the others subdivided regularly and the cubic's zero
        set extracted by marching tetrahedra with every crossing solved on
        the exact cubic. The surface is crack-free across cells and pieces.
        Point data: "Tensor", "Trace" (active), "Magnitude", "Determinant",
        "Mode", "DeviatorMagnitude", "LinearDirection" (points to the linear
        side) and "Normals" (towards the linear side). Show it
        semi-transparent, colored by Trace or Magnitude, with the degenerate
        curves (thesis Fig. 6.1c). On measured data the noise floor keeps
        refinement and subdivision above the noise, and a triangle budget
        bounds the output; points with a NaN or Inf tensor (missing values)
        are left out with the tetrahedra touching them.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="6,9" />
        <Documentation>
          The data set holding the tensor field as point data (any
          vtkDataSet with 3D cells; composite data is processed block by
          block).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputTensors"
                            label="Tensors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The tensor point array (9 components row-major, or 6 components
          XX, YY, ZZ, XY, YZ, XZ); default the active point tensors, e.g. the
          RateOfStrain output of Rate Of Strain Tensor.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SubdivisionLevel"
                         command="SetSubdivisionLevel"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="4" />
        <Documentation>
          Rounds of regular midpoint subdivision of each tetrahedron the
          surface crosses before marching (each edge split into 2^level;
          default 0, the cells themselves): the least level of every
          tetrahedron, raised by the adaptive A-patch subdivision below where
          a sub-tetrahedron may hold more than one sheet, and by one where the
          refinement cannot follow the surface within a face. The accuracy
          comes from the adaptive refinement below.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumSubdivisionLevel"
                         command="SetMaximumSubdivisionLevel"
                         number_of_elements="1"
                         default_values="2">
        <IntRangeDomain name="range" min="0" max="4" />
        <Documentation>
          Adaptive A-patch subdivision (default 2): a tetrahedron one or two
          of whose sub-tetrahedra may hold more than a single sheet of the
          surface (by the A-patch sign test on their Bernstein-Bezier
          coefficients, or monotonicity along a direction) is subdivided
          further, to the first level up to this one that certifies them all;
          neighbours follow its finer curve on the shared faces, so the
          surface stays crack-free. A tetrahedron whose refinement cannot
          follow the surface within a face (the surface leaves the face
          between two of its points) takes one level more (field data
          RaisedTetrahedra). Field data UncertifiedTetrahedra counts those no
          level certifies (left as they are). Not above SubdivisionLevel:
          off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RefinementTolerance"
                            command="SetRefinementTolerance"
                            number_of_elements="1"
                            default_values="0.003">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Adaptive refinement: a triangle edge whose midpoint is farther than
          this fraction of the cell size from the exact surface is split at
          the midpoint's projection onto the surface (default 0.003; 0 turns
          refinement off). Only curved parts get small triangles; the surface
          stays crack-free.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumRefinementDepth"
                         command="SetMaximumRefinementDepth"
                         number_of_elements="1"
                         default_values="4">
        <IntRangeDomain name="range" min="0" max="8" />
        <Documentation>
          How many times an edge may be split by the adaptive refinement
          (default 4; 0 turns refinement off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeNormals"
                         command="SetComputeNormals"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Compute point normals, pointing to the linear side (default on).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NeutralTolerance"
                            command="SetNeutralTolerance"
                            number_of_elements="1"
                            default_values="1e-06">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          When |mode| stays below this value at every point the field is
          neutral everywhere (a neutral volume, e.g. the rate of strain of a
          planar flow): the filter warns and outputs nothing (default 1e-6).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumStrength"
                            command="SetMinimumStrength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Skip tetrahedra whose vertices all have a deviator magnitude below
          this fraction of the largest over the data (default 0: the whole
          surface). Real flows are neutral somewhere wherever their strain is
          weak; a value like 0.05 keeps the surface where the linear/planar
          type matters.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseFloor"
                            command="SetNoiseFloor"
                            number_of_elements="1"
                            default_values="-1">
        <Documentation>
          The noise floor: the typical spectral norm of the noise in the
          deviator, in eigenvalue units. Negative (the default, -1): the
          input's field data NoiseFloor when an upstream filter wrote it
          (Rate Of Strain Tensor, Tensor Smoothing), else estimated from the
          tensors (white noise assumed). 0: an exact field. It drives three
          things: tetrahedra with a vertex below MinimumSignalToNoise noise
          floors are skipped; an edge is refined only where its midpoint is
          farther from the surface than the noise moves the surface there
          (noise floor x spread of the cofactor of the deviator / gradient of
          det(deviator): the distance over which the medium eigenvalue
          changes by the noise floor); a tetrahedron whose Bernstein-Bezier
          coefficients are all within what the noise can change them by is
          not subdivided (field data NoiseLimitedTetrahedra). Field data
          NoiseFloor, NoiseFloorSource (0 estimated, 1 upstream, 2 this
          property) and SearchThreshold record what was used.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSignalToNoise"
                            command="SetMinimumSignalToNoise"
                            number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Tetrahedra with a vertex whose deviator magnitude is below this
          many noise floors are skipped, as by Degenerate Curves (default 3):
          the field's type is indistinguishable from noise there, and a
          region of pure noise gives no surface (field data
          NoiseTetrahedra). 0 keeps them.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumTrianglesPerTetrahedron"
                         command="SetMaximumTrianglesPerTetrahedron"
                         number_of_elements="1"
                         default_values="6">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          The triangle budget (default 6; 0: none): at most this many
          triangles per tetrahedron the surface crosses (field data
          CrossedTetrahedra: a triangle at the base level, or a piece the
          certified adaptive subdivision finds). A surface with more is
          extracted again with less refinement depth, then less adaptive
          subdivision, until it fits, with a warning; field data
          TriangleBudget, RefinementDepthUsed, SubdivisionLevelUsed. A safety
          net for noisy data; clean surfaces curved on the scale of a few
          cells need 2 to 5 triangles per crossed tetrahedron at the default
          refinement (set 0 or more for their full accuracy).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- vtkTracelessSurface -->
    <SourceProxy name="TracelessSurface" class="vtkTracelessSurface"
                 label="Traceless Surface">
      <Documentation short_help="Traceless surface of a 3D symmetric tensor field: where its trace is zero, colored by mode."
                     long_help="Extracts the zero set of the trace of a tensor field (thesis 6.1.1) by contouring, with the interpolated tensor, its magnitude, determinant and mode.">
        Extracts the surface where the trace of a tensor field (a 6- or
        9-component point array) is zero (thesis 6.1.1: it separates
        isotropic expansion from contraction). The trace is linear in each
        cell, so the surface is a plane in each tetrahedron; it is contoured
        with VTK (flying edges on images, the linear-grid contour on
        tetrahedra). Point data: "Tensor", "Trace", "Magnitude",
        "Determinant", "DeviatorMagnitude" and "Mode" (active: color it by
        mode). The rate of strain of a divergence-free flow is traceless
        everywhere: then the filter warns and outputs nothing. On measured
        data the surface is kept only where the trace changes by more than
        MinimumSignalToNoise trace noise floors; points with a NaN or Inf
        tensor (missing values) are left out.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="6,9" />
        <Documentation>
          The data set holding the tensor field as point data (any
          vtkDataSet with 3D cells; composite data is processed block by
          block).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputTensors"
                            label="Tensors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The tensor point array (9 components row-major, or 6 components
          XX, YY, ZZ, XY, YZ, XZ); default the active point tensors, e.g. the
          RateOfStrain output of Rate Of Strain Tensor.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TraceTolerance"
                            command="SetTraceTolerance"
                            number_of_elements="1"
                            default_values="0.02">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          When |trace| stays below this fraction of the largest tensor
          magnitude at every point, the field is traceless everywhere (e.g.
          the rate of strain of an incompressible flow, whose discrete
          divergence is only a truncation error): the filter warns and
          outputs nothing (default 0.02).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeNormals"
                         command="SetComputeNormals"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Compute point normals (default on).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NoiseFloor"
                            command="SetNoiseFloor"
                            number_of_elements="1"
                            default_values="-1">
        <Documentation>
          The trace's noise floor: the typical (median) |trace| of the noise.
          Negative (the default, -1): the input's field data TraceNoiseFloor
          when Rate Of Strain Tensor wrote it, else estimated from the trace
          as white noise (its standard deviation times 0.674). 0: an exact
          field, the whole zero set is kept. Field data TraceNoiseFloor,
          NoiseFloorSource (0 estimated, 1 upstream, 2 this property) and
          SearchThreshold record what was used.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSignalToNoise"
                            command="SetMinimumSignalToNoise"
                            number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          The surface is kept where the trace changes across the cells
          around its points by at least this many trace noise floors
          (default 3): the change of the trace's least-squares linear fit
          over each point's neighbours, so that the fit averages the noise
          out. Elsewhere the zero set is the noise's and is left out (field
          data InsignificantTriangles). 0 keeps the whole zero set.
        </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="Hyperstreamlines" class="vtkHyperstreamlines"
                 label="Hyperstreamlines">
      <Documentation short_help="Lines tangent to the major, medium or minor eigenvector field of a 3D tensor field, from seeds or evenly spaced."
                     long_help="Traces hyperstreamlines (thesis 6.3) along one eigenvector field with an adaptive Runge-Kutta scheme on the interpolated tensor; seeds from a point source or evenly spaced in the volume (Jobard-Lefer, thesis 5.5.2).">
          Traces hyperstreamlines: curves tangent to the major,
          medium or minor eigenvector field of a symmetric tensor
          field (a 6- or 9-component point array; eigenvalues
          sorted l1 >= l2 >= l3). The embedded Dormand-Prince 5(4)
          Runge-Kutta pair with error control integrates on the
          interpolated tensor; eigenvectors have no sign, so every
          stage takes the sign closest to the current direction
          and the tangent never reverses. Lines end at the
          boundary, at degenerate points (the followed eigenvalue
          repeated), at the maximum length or number of steps,
          when the eigenvalue leaves a range, or when they close on
          themselves: a line back on its seed with the seed's
          tangent ends there, closed, after one turn (closed orbit);
          a line back on its own earlier turn elsewhere stops there
          (limit cycle). Seeds are the points
          of the Source input, traced in parallel, or evenly
          spaced lines (Jobard and Lefer adapted to volumes,
          thesis 5.5.2; sequential). Output: polylines with point
          data Eigenvalues, Tangent, TransverseEigenvector1/2 and
          TransverseEigenvalues (the two other eigenvectors and
          eigenvalues, the cross-sections of Hyperstreamline
          Tubes) and ArcLength; cell data SeedId,
          EigenvectorField, StopReasonBackward, StopReasonForward
          (0 not integrated, 1 out of domain, 2 degenerate, 3
          maximum length, 4 maximum steps, 5 eigenvalue range, 6
          too close, 7 piece boundary, 8 closed orbit, 9 limit
          cycle), Closed (1 for a closed orbit, whose polyline ends
          on its first point) and Length. Under MPI, lines
          from the Source seeds are handed over between the pieces
          (two ghost layers are requested) and equal the lines of
          one process; each rank outputs the parts it traced.
          Evenly spaced seeding is sequential: under MPI each piece
          places its own lines, which stop at the other pieces'
          cells (reason 7).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="6,9" />
        <Documentation>
          The data set holding the tensor field as point data (any
          vtkDataSet with 3D cells; composite data is processed
          block by block).
        </Documentation>
      </InputProperty>
      <InputProperty name="Source" port_index="1" command="SetInputConnection"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
      <Hints>
          <Optional />
        </Hints>
        <Documentation>
          Optional: a data set whose points are the seeds (Seeding
          Mode Source); with Evenly Spaced seeding its points are
          the first seeds tried.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputTensors"
                            label="Tensors"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" attribute_type="Tensors"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The tensor point array (9 components row-major, or 6
          components XX, YY, ZZ, XY, YZ, XZ); default the active
          point tensors, else the first 6- or 9-component point
          array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="EigenvectorField"
                         command="SetEigenvectorField"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Major" />
          <Entry value="1" text="Medium" />
          <Entry value="2" text="Minor" />
        </EnumerationDomain>
        <Documentation>
          The eigenvector field the lines follow: Major (default),
          Medium or Minor.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SeedingMode"
                         command="SetSeedingMode"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Source" />
          <Entry value="1" text="Evenly Spaced" />
        </EnumerationDomain>
        <Documentation>
          Source: one line through every point of the Source input
          (in parallel). Evenly Spaced (default): lines at
          Separation Distance from each other filling the volume,
          candidates placed along the two other eigenvectors of
          the lines already traced (sequential).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeparationDistance"
                            command="SetSeparationDistance"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Distance between neighbouring evenly spaced lines, in
          world units; 0 (the default) means 1/20 of the input's
          bounding-box diagonal.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TestDistanceRatio"
                            command="SetTestDistanceRatio"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>
          An evenly spaced line stops when it comes closer than
          this fraction of Separation Distance to another line
          (default 0.5).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepSize"
                            command="SetStepSize"
                            number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="1e-06" />
        <Documentation>
          Initial integration step, in cell sizes (default 0.5).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumStep"
                            command="SetMinimumStep"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="1e-09" />
        <Documentation>
          Smallest step, in cell sizes (default 0.01): lines end
          within it of the boundary and of degenerate points.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumStep"
                            command="SetMaximumStep"
                            number_of_elements="1"
                            default_values="1">
        <DoubleRangeDomain name="range" min="1e-09" />
        <Documentation>
          Largest step, in cell sizes (default 1); Evenly Spaced
          seeding also caps it at half the test distance.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance"
                            command="SetTolerance"
                            number_of_elements="1"
                            default_values="0.0001">
        <DoubleRangeDomain name="range" min="1e-14" max="1" />
        <Documentation>
          Largest local error of a step, in cell sizes (default
          1e-4).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumLength"
                            command="SetMaximumLength"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Largest length of each direction of a line, in world
          units; 0 (the default) means unlimited.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps"
                         command="SetMaximumNumberOfSteps"
                         number_of_elements="1"
                         default_values="10000">
        <IntRangeDomain name="range" min="1" />
        <Documentation>
          Largest number of steps of each direction of a line
          (default 10000).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DegenerateThreshold"
                            command="SetDegenerateThreshold"
                            number_of_elements="1"
                            default_values="0.01">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Lines stop where the gap between the followed eigenvalue
          and its nearest neighbour, divided by the deviator
          magnitude, is below this (default 0.01): the factor of
          the discriminant (eq. 2.22) that vanishes where that
          eigenvalue is repeated.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseEigenvalueRange"
                         command="SetUseEigenvalueRange"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Stop lines where the followed eigenvalue leaves
          Eigenvalue Range (default off).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EigenvalueRange"
                            command="SetEigenvalueRange"
                            number_of_elements="2"
                            default_values="0 1">
        <Documentation>
          The allowed range of the followed eigenvalue when Use
          Eigenvalue Range is on (default 0 1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="IntegrationDirection"
                         command="SetIntegrationDirection"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Forward" />
          <Entry value="1" text="Backward" />
          <Entry value="2" text="Both" />
        </EnumerationDomain>
        <Documentation>
          Trace forward (along the seed's eigenvector with its
          canonical sign), backward, or both (default).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="DetectClosedOrbits"
                         command="SetDetectClosedOrbits"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Stop lines that close on themselves (default on). A line
          that, after at least 4 steps and half a turn, comes back
          within Closed Orbit Tolerance of its seed with the seed's
          tangent in the same sense is a closed orbit: it ends
          exactly on its seed after one turn, its other direction
          (the same orbit) is not traced, both stop reasons are 8
          and Closed is 1. A line that comes back onto its own
          earlier turn elsewhere (it spirals onto a limit cycle)
          stops there with reason 9. Off: such lines wind round
          until the maximum length or number of steps.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ClosedOrbitTolerance"
                            command="SetClosedOrbitTolerance"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="1e-06" max="1" />
        <Documentation>
          How close a line must come back to its seed, or to its
          earlier turn, to count as closed, in cell sizes (default
          0.1); Evenly Spaced seeding also caps it at a tenth of the
          test distance. Field data ClosedOrbitTolerance holds the
          value used, in world units.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NoiseFloor"
                          command="SetNoiseFloor"
                          number_of_elements="1"
                          default_values="-1">
      <Documentation>
        The noise floor of the deviator (eigenvalue units). Negative
        (default -1): the input's field data NoiseFloor (Rate Of Strain
        Tensor, Tensor Smoothing), else estimated from the tensors; 0: an
        exact field.
      </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumSignalToNoise"
                          command="SetMinimumSignalToNoise"
                          number_of_elements="1"
                          default_values="3">
      <DoubleRangeDomain name="range" min="0" />
      <Documentation>
        Lines stop (stop reason 10, below the noise) where the deviator's
        magnitude falls below this times the noise floor: the eigenvectors
        there are the noise's (default 3; 0: never).
      </Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="HyperstreamlineTubes" class="vtkHyperstreamlineTubes"
                 label="Hyperstreamline Tubes">
      <Documentation short_help="Square streamtubes or elliptical hyperstreamline tubes around hyperstreamlines."
                     long_help="Sweeps square cross-sections whose faces follow the two other eigenvectors (thesis 5.5.2), or ellipses scaled by the two other eigenvalues (Delmarcelle-Hesselink), along the output of Hyperstreamlines.">
          Builds tubes around the lines of Hyperstreamlines with
          point normals: Square streamtubes whose four faces are
          normal to the two other eigenvectors (thesis 5.5.2), or
          Elliptical hyperstreamline tubes whose semi-axes along
          the two other eigenvectors are scaled by the absolute
          values of their eigenvalues (Delmarcelle and Hesselink).
          Optionally tapered towards the line ends. The lines'
          point and cell arrays are passed on, so the tubes can be
          colored by Eigenvalues.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The output of Hyperstreamlines.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="TubeShape"
                         command="SetTubeShape"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Square" />
          <Entry value="1" text="Elliptical" />
        </EnumerationDomain>
        <Documentation>
          Square (default) or Elliptical cross-sections.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius"
                            command="SetRadius"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Half-width of the tubes (the largest semi-axis of
          elliptical ones) in world units; 0 (the default) means
          0.2 times the lines' separation distance, or 0.005 of
          the bounding-box diagonal when the lines were seeded
          from a source.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides"
                         command="SetNumberOfSides"
                         number_of_elements="1"
                         default_values="12">
        <IntRangeDomain name="range" min="3" max="256" />
        <Documentation>
          Vertices of elliptical cross-sections (default 12).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumRadiusFactor"
                            command="SetMinimumRadiusFactor"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Smallest semi-axis of elliptical tubes relative to
          Radius (default 0.1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Tapering"
                         command="SetTapering"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Narrow the tubes towards both line ends (default off).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TaperLength"
                            command="SetTaperLength"
                            number_of_elements="1"
                            default_values="10">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Length of the tapered ends, in radii (default 10).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Capping"
                         command="SetCapping"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Close the tube ends (default on).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
