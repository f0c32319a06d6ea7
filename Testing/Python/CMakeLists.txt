# Python tests: the `tensorscope` package from /usr/bin/python3, the CLI, and
# the CLI's picture against its baseline.
tensorscope_add_python_test(NAME Python.Import SCRIPT test_import.py)
tensorscope_add_python_test(NAME Python.Pipeline SCRIPT test_pipeline.py)
tensorscope_add_python_test(NAME Python.BadInput SCRIPT test_bad_input.py)
tensorscope_add_python_test(NAME CLI.Usage SCRIPT test_cli.py ARGS usage)
tensorscope_add_python_test(NAME CLI.Errors SCRIPT test_cli.py ARGS errors)
tensorscope_add_python_test(NAME CLI.Sources SCRIPT test_cli.py ARGS sources)
tensorscope_add_python_test(NAME CLI.Noise SCRIPT test_cli.py ARGS noise)
tensorscope_add_python_test(NAME CLI.RealData SCRIPT test_cli.py ARGS realdata LABELS data)
# Input formats (Apps/tensorscope/tsReaders.h): PLOT3D, EnSight, raw volumes.
tensorscope_add_python_test(NAME CLI.Readers.PLOT3D SCRIPT test_cli_readers.py ARGS plot3d LABELS data)
tensorscope_add_python_test(NAME CLI.Readers.PLOT3DLinear SCRIPT test_cli_readers.py ARGS plot3dlinear)
tensorscope_add_python_test(NAME CLI.Readers.EnSight SCRIPT test_cli_readers.py ARGS ensight)
tensorscope_add_python_test(NAME CLI.Readers.Raw SCRIPT test_cli_readers.py ARGS raw)
tensorscope_add_python_test(NAME CLI.Readers.Errors SCRIPT test_cli_readers.py ARGS errors)
tensorscope_add_python_test(NAME CLI.Picture SCRIPT test_cli_picture.py LABELS rendering)
tensorscope_add_python_test(NAME CLI.PictureRealData SCRIPT test_cli_picture_real.py LABELS rendering data)
tensorscope_add_python_test(NAME Python.DegenerateCurvesSullivan SCRIPT test_degenerate_sullivan.py)
tensorscope_add_python_test(NAME Python.DegenerateCurvesWinding SCRIPT test_degenerate_winding.py)
tensorscope_add_python_test(NAME Python.DegenerateCurvesRegion SCRIPT test_degenerate_region.py)
tensorscope_add_python_test(NAME Python.DegenerateCurvesGeneric SCRIPT test_degenerate_generic.py)
tensorscope_add_python_test(NAME Python.DegenerateCurvesGaps SCRIPT test_degenerate_gaps.py)
tensorscope_add_python_test(NAME Python.HyperstreamlinesImages SCRIPT test_hyperstreamlines_pictures.py
  ARGS images LABELS rendering)
tensorscope_add_python_test(NAME Python.HyperstreamlinesNotch SCRIPT test_hyperstreamlines_pictures.py
  ARGS notch LABELS rendering data)
tensorscope_add_python_test(NAME Python.NeutralSurfaceStrength SCRIPT test_neutral_strength.py)
tensorscope_add_python_test(NAME Python.GlyphsFigure66 SCRIPT test_glyphs.py ARGS table LABELS rendering)
tensorscope_add_python_test(NAME Python.GlyphsNotch SCRIPT test_glyphs.py ARGS notch LABELS rendering data)
tensorscope_add_python_test(NAME Python.GlyphMapperFigure66 SCRIPT test_glyphs.py ARGS mapper LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSyLIC SCRIPT test_nrosy_lic.py ARGS filter)
tensorscope_add_python_test(NAME CLI.NRoSyLIC SCRIPT test_nrosy_lic.py ARGS cli)
tensorscope_add_python_test(NAME CLI.NRoSySurfaceLIC SCRIPT test_nrosy_lic.py ARGS cli-surface LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSy SCRIPT test_nrosy.py ARGS pipeline)
tensorscope_add_python_test(NAME Python.NRoSyImage SCRIPT test_nrosy.py ARGS image LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSyDesign SCRIPT test_nrosy_design.py ARGS relaxation)
tensorscope_add_python_test(NAME CLI.RoSyDesignEditing SCRIPT test_nrosy_design.py ARGS cli)
tensorscope_add_python_test(NAME Python.NRoSyDesignGeometry SCRIPT test_nrosy_design.py ARGS geometry LABELS data)
tensorscope_add_python_test(NAME CLI.RoSy SCRIPT test_nrosy.py ARGS cli)
tensorscope_add_python_test(NAME Python.NRoSyHatchingImage SCRIPT test_nrosy_applications.py ARGS hatching
  LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSyRemeshingImage SCRIPT test_nrosy_applications.py ARGS remeshing
  LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSyGeometryAwareImage SCRIPT test_nrosy_applications.py ARGS geometry
  LABELS rendering)
tensorscope_add_python_test(NAME CLI.RoSyDesignApplications SCRIPT test_nrosy_applications.py ARGS cli
  LABELS rendering)
# vtkNRoSySurfaceLICMapper (GPU N-RoSy LIC on surfaces, issue #9).
tensorscope_add_python_test(NAME Python.NRoSySurfaceLICMapper.Sphere SCRIPT test_nrosy_surface_lic_mapper.py ARGS sphere LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSySurfaceLICMapper.Torus SCRIPT test_nrosy_surface_lic_mapper.py ARGS torus LABELS rendering)
tensorscope_add_python_test(NAME Python.NRoSySurfaceLICMapper.Bunny SCRIPT test_nrosy_surface_lic_mapper.py ARGS bunny LABELS rendering data)
tensorscope_add_python_test(NAME Python.NRoSySurfaceLICMapper.Planar SCRIPT test_nrosy_surface_lic_mapper.py ARGS planar LABELS rendering TIMEOUT 600)
tensorscope_add_python_test(NAME Python.NRoSySurfaceLICMapper.BadInput SCRIPT test_nrosy_surface_lic_mapper.py ARGS bad LABELS rendering)
# Noise and significance (docs/noise.md): the degenerate curves of three
# analytic flows under 1/5/10% velocity noise, with the CLI's defaults.
tensorscope_add_python_test(NAME Python.NoiseRobustness SCRIPT test_noise_robustness.py TIMEOUT 1200)
# What the scale does to the clean flows' curves.
tensorscope_add_python_test(NAME Python.SmoothingBias SCRIPT test_smoothing_bias.py TIMEOUT 600)
# The shared real data sets: stable significant curves under 1% noise, and
# missing values (skipped when ../shared/data is absent).
tensorscope_add_python_test(NAME Python.NoiseRealDataStability SCRIPT test_noise_real_data.py ARGS stability LABELS data TIMEOUT 1200)
tensorscope_add_python_test(NAME Python.NoiseRealDataMissingValues SCRIPT test_noise_real_data.py ARGS missing LABELS data)
