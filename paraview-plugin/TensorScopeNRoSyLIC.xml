<ServerManagerConfiguration>
  <!--
    TensorScope N-RoSy visualization (thesis chapter 4): LIC of planar N-RoSy
    fields on the CPU (vtkNRoSyLIC2D).
  -->
  <ProxyGroup name="filters">

    <!-- ================================================================ -->
    <SourceProxy name="NRoSyLIC2D" class="vtkNRoSyLIC2D" label="N-RoSy LIC 2D">
      <Documentation short_help="Line integral convolution of a planar N-RoSy field showing all N directions (thesis 4.1)."
                     long_help="Renders a planar N-RoSy field (one member vector per point plus the order N) as a LIC texture: decomposition into member vector fields with the breaking-angle rule, LIC of each over one white noise, artifact-reducing blending and contrast correction (thesis 4.1); or the naive N-RoSy LIC (4.2).">
        Renders a planar N-RoSy field as a line integral convolution image
        that shows all N directions at every pixel (thesis 4.1). The input is
        image data in the XY plane (one slice; the output has its geometry)
        or a planar triangle mesh in a plane of constant z (rasterized onto a
        Resolution x Resolution image; pixels outside the mesh are 0 and
        marked in vtkValidPointMask). The field is one member vector per
        point (2 or 3 components, only x and y are used, the length is the
        strength) and the order N. The filter decomposes the field into M = N
        (odd N) or N/2 (even N) member vector fields with the breaking-angle
        rule of 4.1.1.1 and a second set with breaking angles shifted by
        pi/N, convolves one binary white noise along each with a box kernel,
        blends each set uniformly into I and I', blends I and I' with weights
        that vanish on the breaking lines of each set (4.1.1.3), and corrects
        the contrast with P = s sqrt(M)(P - 0.5) + 0.5 (eq. 4.3). The output
        point array "LIC" holds the image in [0, 1]. Empty inputs, missing or
        non-finite arrays, other component counts, N &lt;= 0, fields that are
        zero everywhere, 3D images and non-planar meshes are rejected with an
        error.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"
                          number_of_components="2,3" />
        <Documentation>
          Image data in the XY plane or a planar triangle mesh carrying the
          N-RoSy field as a point array of member vectors.
        </Documentation>
      </InputProperty>
      <StringVectorProperty name="SelectInputVectors"
                            label="Member Vectors"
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
          The N-RoSy field: a point array with 2 or 3 components holding one
          member vector per point (any member; its length is the strength,
          zero marks a singular point). Default: the active point vectors.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Order" command="SetOrder"
                         number_of_elements="1" default_values="0">
        <Documentation>
          The order N of the N-RoSy field (default 0: read it from the
          input's field data array RoSyOrder). Must be positive.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="KernelLength" command="SetKernelLength"
                            number_of_elements="1" default_values="20">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Total length of the box convolution kernel in pixels, half forward
          and half backward along the streamline (default 20). Longer kernels
          give smoother streaks with less contrast (Fig. 4.5).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StepSize" command="SetStepSize"
                            number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>
          Integration step along the streamlines in pixels (midpoint rule;
          default 0.5).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NoiseResolution" command="SetNoiseResolution"
                         number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="65536" />
        <Documentation>
          Number of white-noise texels along x (default 0: one texel per
          pixel). Smaller values give coarser, wider streaks.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Seed" command="SetSeed"
                         number_of_elements="1" default_values="1">
        <Documentation>
          Seed of the binary white-noise texture (default 1); the same seed
          gives the same image.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ContrastCorrection" command="SetContrastCorrection"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Correct the contrast lost by blending M images, P = s sqrt(M)(P -
          0.5) + 0.5 (eq. 4.3; default on).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ContrastEnhancement" command="SetContrastEnhancement"
                            number_of_elements="1" default_values="1.4">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          The factor s of the contrast correction (default 1.4, the thesis'
          value; 1 restores the contrast of one LIC image exactly, larger
          values enhance it).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="OutputIntermediates" command="SetOutputIntermediates"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Also output the intermediate images: I0 ... (one per member field),
          IPrime0 ... (shifted set), their blends I and IPrime before the
          contrast correction, and WeightI, the weight of I (default off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Naive" command="SetNaive"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Use the naive N-RoSy LIC of thesis 4.2 instead (at every step the
          member closest to the previous direction; the benchmark baseline;
          default off).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FastLIC" command="SetFastLIC"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Fast LIC: each traced streamline serves every pixel it crosses
          (about 4x faster, slightly smoother; default off, one kernel per
          pixel). Ignored with Naive.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution"
                         number_of_elements="1" default_values="512">
        <IntRangeDomain name="range" min="2" max="16384" />
        <Documentation>
          Output image size in pixels (Resolution x Resolution) for
          triangle-mesh input (default 512); ignored for image input.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>

  </ProxyGroup>
</ServerManagerConfiguration>
