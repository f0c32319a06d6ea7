<ServerManagerConfiguration>
  <!--
    TensorScope glyphs (thesis 6.3, Fig. 6.6): traceless superquadric tensor
    glyphs and the ellipsoid, box and superquadric glyphs for comparison.
    The GPU mapper (vtkTracelessGlyphMapper) is available from pvpython /
    pvbatch scripts through the tensorscope Python package.
  -->
  <ProxyGroup name="filters">
    <!-- ================================================================ -->
    <SourceProxy name="TracelessSuperquadricGlyphs" class="vtkTracelessSuperquadricGlyphs"
                 label="Traceless Superquadric Glyphs">
      <Documentation short_help="Tensor glyphs: traceless superquadrics (thesis 6.3), superquadrics, ellipsoids, boxes."
                     long_help="One glyph per sampled point, oriented by the eigenvectors and shaped by the eigenvalues of the point tensors (Fig. 6.6).">
          One glyph per (sampled) input point, oriented by the
          eigenvectors and shaped by the eigenvalues of the point's
          symmetric tensor. Traceless superquadric glyphs (thesis
          6.3): degenerate tensors are cylinders around the non-
          degenerate eigenvector with a band around the middle,
          neutral tensors flat gray disks normal to the medium
          eigenvector with two bands, and in between rounded boxes
          that morph continuously; linear glyphs green, planar red.
          Superquadric, Ellipsoid and Box glyphs for comparison.
          Output: triangles with Normals, GlyphColors, GlyphBand and
          the tensor invariants on every glyph point; NaN tensors are
          skipped with a warning, zero tensors get no glyph. For
          glyphs on a cut plane apply a Slice filter first.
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
          Any data set with a tensor point array (composite data is
          processed block by block).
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
      <IntVectorProperty name="GlyphType"
                         command="SetGlyphType"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Traceless Superquadric" />
          <Entry value="1" text="Superquadric" />
          <Entry value="2" text="Ellipsoid" />
          <Entry value="3" text="Box" />
        </EnumerationDomain>
        <Documentation>
          Glyph family (Fig. 6.6): Traceless Superquadric (default;
          cylinders for degenerate tensors, flat disks for neutral
          tensors, rounded boxes in between, bands on the faces whose
          eigenvalues share a sign), Kindlmann's Superquadric,
          Ellipsoid or Box.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Traceless"
                         command="SetTraceless"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Remove the trace first (glyph the deviator, the fourth row
          of Fig. 6.6). Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScaleFactor"
                            command="SetScaleFactor"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Glyph size: radii are Scale Factor times the absolute
          eigenvalues (Scale By Magnitude), else the largest radius is
          Scale Factor. Default 1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScaleByMagnitude"
                         command="SetScaleByMagnitude"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Scale the radii by the eigenvalues' magnitudes. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ClampScaling"
                         command="SetClampScaling"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Limit the largest radius to Max Radius. Default off.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxRadius"
                            command="SetMaxRadius"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Largest radius with Clamp Scaling, in world units. Default
          1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumRadius"
                            command="SetMinimumRadius"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0.001" max="1" />
        <Documentation>
          Smallest radius relative to the largest (the thickness of
          flat glyphs). Default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ThetaResolution"
                         command="SetThetaResolution"
                         number_of_elements="1"
                         default_values="16">
        <IntRangeDomain name="range" min="4" max="512" />
        <Documentation>
          Grid columns around the glyph axis. Default 16.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PhiResolution"
                         command="SetPhiResolution"
                         number_of_elements="1"
                         default_values="8">
        <IntRangeDomain name="range" min="2" max="512" />
        <Documentation>
          Grid rows from pole to pole. Default 8.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EdgeSharpness"
                            command="SetEdgeSharpness"
                            number_of_elements="1"
                            default_values="0.3">
        <DoubleRangeDomain name="range" min="0.05" max="1" />
        <Documentation>
          Roundness of the traceless superquadric's edges and caps (1
          round, 0.05 sharp); boxes use half of it. Default 0.3.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gamma"
                            command="SetGamma"
                            number_of_elements="1"
                            default_values="3.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Kindlmann's sharpness of Superquadric glyphs. Default 3.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplingMode"
                         command="SetSamplingMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="All" />
          <Entry value="1" text="Stride" />
          <Entry value="2" text="Random" />
          <Entry value="3" text="Jittered" />
        </EnumerationDomain>
        <Documentation>
          Which points get a glyph: All (default), every Stride-th
          point, a Random subset of Maximum Number Of Glyphs points,
          or Jittered (one random point in each of Maximum Number Of
          Glyphs consecutive id ranges). For glyphs on a cut plane,
          apply a Slice filter first.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Stride"
                         command="SetStride"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" />
        <Documentation>
          Point stride of Stride sampling. Default 1.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfGlyphs"
                         command="SetMaximumNumberOfGlyphs"
                         number_of_elements="1"
                         default_values="1000">
        <Documentation>
          Number of glyphs of Random and Jittered sampling. Default
          1000.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="Seed"
                         command="SetSeed"
                         number_of_elements="1"
                         default_values="0">
        <Documentation>
          Random seed of Random and Jittered sampling. Default 0.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ComputeNormals"
                         command="SetComputeNormals"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Point normals (Normals). Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ColorGlyphs"
                         command="SetColorGlyphs"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          RGB point colors GlyphColors (shown with Map Scalars off)
          and the GlyphBand array. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Bands"
                         command="SetBands"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Bands on the faces whose eigenvalues share a sign (linear
          band around the major eigenvector, planar band around the
          minor one, both near neutral tensors). Default on.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BandWidth"
                            command="SetBandWidth"
                            number_of_elements="1"
                            default_values="0.15">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Half width of the bands relative to the glyph's radius
          across them. Default 0.15.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NeutralWidth"
                            command="SetNeutralWidth"
                            number_of_elements="1"
                            default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Width in the lune coordinate of the neutral color blend and
          of the glyphs with both bands. Default 0.1.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LinearColor"
                            command="SetLinearColor"
                            number_of_elements="3"
                            default_values="0.13 0.7 0.2">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ColorGlyphs" value="1" />
        </Hints>
        <Documentation>
          Color of linear glyphs (default green).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PlanarColor"
                            command="SetPlanarColor"
                            number_of_elements="3"
                            default_values="0.85 0.16 0.12">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ColorGlyphs" value="1" />
        </Hints>
        <Documentation>
          Color of planar glyphs (default red).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="NeutralColor"
                            command="SetNeutralColor"
                            number_of_elements="3"
                            default_values="0.55 0.55 0.55">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ColorGlyphs" value="1" />
        </Hints>
        <Documentation>
          Color of neutral glyphs (default gray).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BodyLightness"
                            command="SetBodyLightness"
                            number_of_elements="1"
                            default_values="0.45">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          How much of white the glyph body holds; the bands are
          saturated. Default 0.45.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CopyInvariants"
                         command="SetCopyInvariants"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Copy the input point id and the tensor invariants (Trace,
          Magnitude, DeviatorMagnitude, Mode, LuneTheta, LunePhi,
          TensorClass) to the glyph points, for coloring. Default on.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputPointsPrecision"
                         command="SetOutputPointsPrecision"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Single" />
          <Entry value="1" text="Double" />
        </EnumerationDomain>
        <Documentation>
          Precision of the output points: Single (default) or Double.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="TensorScope" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
