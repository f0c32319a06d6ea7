<ServerManagerConfiguration>
  <!--
    TensorScope N-RoSy fields on planes and surfaces (thesis 3.1-3.3.1).
    One proxy per VTK class; every property mirrors a Set method with the
    class' default.
  -->
  <ProxyGroup name="sources">
    <!-- ================================================================ -->
    <SourceProxy name="NRoSyMeshSource" class="vtkNRoSyMeshSource" label="N-RoSy Mesh Source">
      <Documentation short_help="Procedural triangle meshes for N-RoSy fields: plane, disk, sphere, torus, genus 2, two cubes, Platonic solids."
                     long_help="Test surfaces of thesis 3.2.1 (Fig. 3.2, 3.4); the Platonic solids come with their natural N-RoSy field.">
        Planar, closed and open test surfaces: plane [-1,1]^2, unit
        disk, icosphere, torus (radii 1, 0.4), a rounded plate with two
        holes (genus 2), two rounded cubes joined by a bar (Fig. 3.4), and
        the Platonic solids on the unit sphere, flat-subdivided. The
        Platonic solids carry their natural N-RoSy (point array
        NaturalField, field data RoSyOrder 2, 4, 3, 6, 10) with one
        singularity of index 1/N at every corner. Field data
        EulerCharacteristic.
      </Documentation>
      <IntVectorProperty name="MeshType" command="SetMeshType"
                         number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="plane" />
          <Entry value="1" text="disk" />
          <Entry value="2" text="sphere" />
          <Entry value="3" text="torus" />
          <Entry value="4" text="genus2" />
          <Entry value="5" text="two-cubes" />
          <Entry value="6" text="tetrahedron" />
          <Entry value="7" text="cube" />
          <Entry value="8" text="octahedron" />
          <Entry value="9" text="icosahedron" />
          <Entry value="10" text="dodecahedron" />
        </EnumerationDomain>
        <Documentation>
          Which mesh (default sphere).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution"
                         number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="0" max="64" />
        <Documentation>
          Grid size (plane; 0 means 16), rings (disk), subdivision levels (sphere, Platonic solids), a quarter of the segments around (torus), voxel-face splits (genus 2, two cubes). Default 3.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>

  <ProxyGroup name="filters">
    <!-- ================================================================ -->
    <SourceProxy name="NRoSyBasisField" class="vtkNRoSyBasisField" label="N-RoSy Basis Field">
      <Documentation short_help="Create an N-RoSy field: blend planar basis fields (eq. 3.14) or project a 3D vector or tensor onto a surface."
                     long_help="Design mode: design elements (centre, order L, phase, falloff) blended in the xy plane (thesis 3.3.1). Project mode: tangent part of a vector, or major eigenvector of a tensor as 2-RoSy / 4-RoSy cross field.">
        Design: the representation vector is the sum over the
        elements of exp(-d rho^2) (cos(L theta + N theta0), sin(L theta +
        N theta0)) about each centre (eq. 3.14), using the points' x and
        y. Project: a 3-component point array gives its tangent part as
        member vector; a 9- or 6-component symmetric tensor gives the
        major eigenvector of its restriction to the tangent plane (N = 2
        line field, N = 4 cross field), strength (l1 - l2)/2. Output: the
        input plus the point array RoSyField (active vectors) and field
        data RoSyOrder.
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
                          number_of_components="3,6,9" optional="1" />
        <Documentation>
          Design: any data set (a planar mesh, image data). Project: a
          vtkPolyData surface of triangles with a 3-, 6- or 9-component
          point array.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode"
                         number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Design" />
          <Entry value="1" text="Project" />
        </EnumerationDomain>
        <Documentation>
          Design (default): blend the design elements. Project: project
          the selected array onto the surface.
        </Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="SelectInputArray"
                            label="Array To Project"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2">
        <ArrayListDomain name="array_list" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Project mode: the vector (3 components) or symmetric tensor (9,
          or 6 as XX, YY, ZZ, XY, YZ, XZ) point array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="4">
        <Documentation>
          Order N of the field, at least 1. Default 4.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Elements" command="AddElement"
                            clean_command="RemoveAllElements"
                            repeat_command="1"
                            number_of_elements_per_command="5"
                            use_index="0"
                            number_of_elements="5"
                            default_values="0 0 1 0 1">
        <Documentation>
          Design elements, five numbers each: centre x, centre y, order L
          (an integer: 0 regular, +-1 first-order singular, higher
          allowed), phase theta0 in radians (direction of a regular
          element; turns a source into a sink or centre for N = 1),
          falloff d. Default one element (0, 0, 1, 0, 1).
        </Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="OutputArrayName" command="SetOutputArrayName"
                            number_of_elements="1" default_values="RoSyField">
        <Documentation>
          Name of the output point array (default RoSyField).
        </Documentation>
      </StringVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="NRoSySingularities" class="vtkNRoSySingularities" label="N-RoSy Singularities">
      <Documentation short_help="Singularities of an N-RoSy field on a triangle mesh with their fractional index k/N."
                     long_help="Winding of the representation vector with parallel transport around every triangle (thesis 3.2.1, 3.2.3); exact integer k, so the indices of a closed mesh sum to its Euler characteristic.">
        Every triangle's integer k comes from the wrapped changes of the
        representation vector along its edges, compared by parallel
        transport of the vertex frames (eq. 3.16), plus N times the
        triangle's holonomy; computed from integers, so on a closed mesh
        the indices sum exactly to the Euler characteristic. A singular
        triangle gets a vertex at the zero of the linear representation
        field, with point arrays Index (k/N), IndexNumerator, Order, Sign,
        TriangleId, Jacobian; field data IndexSum, IndexNumeratorSum,
        EulerCharacteristic, BoundaryEdges, ZeroVectors, RoSyOrder.
        Zero vectors count as angle 0.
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
                          number_of_components="3" />
        <Documentation>
          A vtkPolyData surface of triangles (apply Triangulate first) with the N-RoSy field as a 3-component point array.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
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
          The N-RoSy field: a 3-component point array holding one
          tangent member vector per vertex, its length the strength
          R; default the active point vectors, else the first
          3-component point array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N of the field; 0 (the default) takes the input's field data RoSyOrder (written by the other N-RoSy filters and the mesh source).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="NRoSySeparatrices" class="vtkNRoSySeparatrices" label="N-RoSy Separatrices">
      <Documentation short_help="Separatrices of the singularities of an N-RoSy field (eq. 3.10, 3.13), traced on the surface."
                     long_help="Directions from the linearization of the representation field (roots of an (N+1)-degree polynomial via a companion matrix), incoming ones for odd N, traced from a point near the singularity (thesis 3.2.2).">
        For every singularity, the separatrix directions solve eq. 3.10
        (outgoing) and, for odd N, eq. 3.13 (incoming); each is traced
        from SeedOffset away from the singularity, following the member
        vector closest to the previous direction (the field's negative for
        incoming ones). Output: polylines with cell data SingularityId,
        Incoming, Order, IndexNumerator, Length.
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
                          number_of_components="3" />
        <Documentation>
          A vtkPolyData surface of triangles (apply Triangulate first) with the N-RoSy field as a 3-component point array.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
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
          The N-RoSy field: a 3-component point array holding one
          tangent member vector per vertex, its length the strength
          R; default the active point vectors, else the first
          3-component point array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N of the field; 0 (the default) takes the input's field data RoSyOrder (written by the other N-RoSy filters and the mesh source).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="StepLength" command="SetStepLength"
                            number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="1e-06" max="100" />
        <Documentation>
          Step length in mean edge lengths (default 0.25).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SeedOffset" command="SetSeedOffset"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="1e-06" max="100" />
        <Documentation>
          Distance of the first traced point from the singularity, in mean edge lengths (default 0.5).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumLength" command="SetMaximumLength"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e+300" />
        <Documentation>
          Maximum separatrix length in bounding-box diagonals (default 1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" command="SetMaximumNumberOfSteps"
                         number_of_elements="1" default_values="10000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="2147483647" />
        <Documentation>
          Maximum number of steps per separatrix (default 10000).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="IncludeIncoming" command="SetIncludeIncoming"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Keep the incoming separatrices of odd N (default on).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="NRoSyStreamlines" class="vtkNRoSyStreamlines" label="N-RoSy Streamlines">
      <Documentation short_help="Streamlines of an N-RoSy field on a surface, from seeds or evenly spaced."
                     long_help="At every step the member vector closest to the previous direction (thesis 3.2.2); straight walking across triangles; evenly spaced seeding after Jobard and Lefer.">
        Traces curves of an N-RoSy field: the representation vector is
        interpolated linearly in each triangle, the curve follows the
        member closest to its previous direction (midpoint rule) and walks
        straight across edges. Seeds: the points of the Source input
        (every distinct line direction through each seed, both ways), or
        evenly spaced lines when no Source is connected or Evenly Spaced
        is on. Output: polylines with cell data SeedId and Family.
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
                          number_of_components="3" />
        <Documentation>
          A vtkPolyData surface of triangles (apply Triangulate first) with the N-RoSy field as a 3-component point array.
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
          Optional: a data set whose points are the seeds (moved to the
          closest surface point).
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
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
          The N-RoSy field: a 3-component point array holding one
          tangent member vector per vertex, its length the strength
          R; default the active point vectors, else the first
          3-component point array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N of the field; 0 (the default) takes the input's field data RoSyOrder (written by the other N-RoSy filters and the mesh source).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EvenlySpaced" command="SetEvenlySpaced"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Evenly spaced seeding even when a Source is connected (default off).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeparationDistance" command="SetSeparationDistance"
                            number_of_elements="1" default_values="0.03">
        <DoubleRangeDomain name="range" min="1e-06" max="1" />
        <Documentation>
          Separation of evenly spaced lines in bounding-box diagonals (default 0.03).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TestDistanceRatio" command="SetTestDistanceRatio"
                            number_of_elements="1" default_values="0.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>
          Lines stop at this fraction of the separation from nearly parallel lines (default 0.5).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepLength" command="SetStepLength"
                            number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="1e-06" max="100" />
        <Documentation>
          Step length in mean edge lengths (default 0.25).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumLength" command="SetMaximumLength"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1e+300" />
        <Documentation>
          Maximum length of each half line in bounding-box diagonals (default 1).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfSteps" command="SetMaximumNumberOfSteps"
                         number_of_elements="1" default_values="4000" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="2147483647" />
        <Documentation>
          Maximum number of steps of each half line (default 4000).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

    <!-- ================================================================ -->
    <SourceProxy name="NRoSyGlyphs" class="vtkNRoSyGlyphs" label="N-RoSy Glyphs">
      <Documentation short_help="N line segments or arrows per point showing the member vectors of an N-RoSy field."
                     long_help="Glyphs of an N-RoSy field on a surface: the N member vectors (eq. 3.1) of every Stride-th vertex as tangent segments or arrows.">
        Draws the N member vectors of every Stride-th vertex as line
        segments (or arrows, to tell odd N apart) tangent to the surface,
        of length Scale mean edge lengths (times R / largest R with Scale
        By Strength). Output: polylines with cell data Member.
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
                          number_of_components="3" />
        <Documentation>
          A vtkPolyData surface of triangles (apply Triangulate first) with the N-RoSy field as a 3-component point array.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Field"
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
          The N-RoSy field: a 3-component point array holding one
          tangent member vector per vertex, its length the strength
          R; default the active point vectors, else the first
          3-component point array.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          Order N of the field; 0 (the default) takes the input's field data RoSyOrder (written by the other N-RoSy filters and the mesh source).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Scale" command="SetScale"
                            number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0" max="1e+300" />
        <Documentation>
          Glyph length in mean edge lengths (default 0.8).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Stride" command="SetStride"
                         number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1" max="2147483647" />
        <Documentation>
          Use every Stride-th vertex (default 1).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ScaleByStrength" command="SetScaleByStrength"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Scale the glyphs by strength relative to the largest (default off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Arrows" command="SetArrows"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Arrow heads (default on).
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
