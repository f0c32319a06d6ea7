# ParaView tests: the plugin driven through paraview.simple in pvbatch (and
# pvpython), comparing with the `tensorscope` Python package in the same
# process. Test names start with "ParaView."; label "paraview" ("data" for
# the one that reads the shared real data and skips, exit 125, without it).
#
#   ParaView.Proxies[.pvpython]  every proxy, label/menu/documentation, XML
#                                defaults == C++ defaults, property round trip
#   ParaView.Consistency         proxies == C++/Python bit for bit; ABC flow
#                                against the analytic strain
#   ParaView.BadInput            errors, empty output, no crash
#   ParaView.Composite           multiblock / partitioned collection input
#   ParaView.RealData.Exodus     disk_out_ref.ex2 (skips when absent)
find_program(TENSORSCOPE_PVBATCH NAMES pvbatch
  HINTS "${ParaView_PREFIX_PATH}/bin" "${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_BINDIR}"
  DOC "pvbatch used by the ParaView tests")
find_program(TENSORSCOPE_PVPYTHON NAMES pvpython
  HINTS "${ParaView_PREFIX_PATH}/bin" "${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_BINDIR}"
  DOC "pvpython used by the ParaView tests")
if (NOT TENSORSCOPE_PVBATCH OR NOT TENSORSCOPE_WRAP_PYTHON)
  message(STATUS "TensorScope: pvbatch or the Python wrapping missing; ParaView tests disabled")
  return ()
endif ()

# tensorscope_add_pvbatch_test(<name> <script> [LABELS ...] [PROGRAM <exe>])
function (tensorscope_add_pvbatch_test name script)
  cmake_parse_arguments(PARSE_ARGV 2 _t "" "PROGRAM;TIMEOUT" "LABELS")
  if (NOT _t_PROGRAM)
    set(_t_PROGRAM "${TENSORSCOPE_PVBATCH}")
  endif ()
  if (NOT _t_TIMEOUT)
    set(_t_TIMEOUT 300)
  endif ()
  add_test(NAME "${name}"
    COMMAND "${_t_PROGRAM}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
  set_tests_properties("${name}" PROPERTIES
    ENVIRONMENT "${TENSORSCOPE_TEST_ENVIRONMENT}"
    LABELS "paraview;${_t_LABELS}"
    SKIP_RETURN_CODE 125
    TIMEOUT "${_t_TIMEOUT}"
    # The plugin and the Python package must be built first.
    REQUIRED_FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TensorScope/TensorScope.so")
endfunction ()

tensorscope_add_pvbatch_test(ParaView.Proxies test_pv_proxies.py)
if (TENSORSCOPE_PVPYTHON)
  tensorscope_add_pvbatch_test(ParaView.Proxies.pvpython test_pv_proxies.py
    PROGRAM "${TENSORSCOPE_PVPYTHON}")
endif ()
tensorscope_add_pvbatch_test(ParaView.Consistency test_pv_consistency.py)
tensorscope_add_pvbatch_test(ParaView.BadInput test_pv_bad_input.py)
tensorscope_add_pvbatch_test(ParaView.Composite test_pv_composite.py)
tensorscope_add_pvbatch_test(ParaView.RealData.Exodus test_pv_exodus.py LABELS data)

# The GUI: the paraview application loads the plugin and runs a pipeline of
# its filters without choosing arrays explicitly (the defaults must work).
find_program(TENSORSCOPE_PARAVIEW_GUI NAMES paraview
  HINTS "${ParaView_PREFIX_PATH}/bin" DOC "the ParaView GUI used by ParaView.GUI")
if (TENSORSCOPE_PARAVIEW_GUI)
  add_test(NAME ParaView.GUI
    COMMAND "${TENSORSCOPE_PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/test_pv_gui.py" --exit)
  set_tests_properties(ParaView.GUI PROPERTIES
    ENVIRONMENT "${TENSORSCOPE_TEST_ENVIRONMENT}"
    LABELS "paraview;rendering"
    TIMEOUT 300
    PASS_REGULAR_EXPRESSION "TensorScope GUI OK"
    FAIL_REGULAR_EXPRESSION "ERR\\|;Traceback"
    REQUIRED_FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TensorScope/TensorScope.so")
endif ()
tensorscope_add_pvbatch_test(ParaView.DegenerateCurves test_pv_degenerate.py)
tensorscope_add_pvbatch_test(ParaView.Surfaces test_pv_surfaces.py)
tensorscope_add_pvbatch_test(ParaView.Hyperstreamlines test_pv_hyperstreamlines.py)
tensorscope_add_pvbatch_test(ParaView.Glyphs test_pv_glyphs.py LABELS rendering)
tensorscope_add_pvbatch_test(ParaView.NRoSyLIC test_pv_nrosy_lic.py)
tensorscope_add_pvbatch_test(ParaView.NRoSySurfaceLIC test_pv_nrosy_surface_lic.py LABELS rendering)
tensorscope_add_pvbatch_test(ParaView.NRoSySurfaceLIC.Bunny test_pv_nrosy_surface_lic_bunny.py LABELS rendering data)
tensorscope_add_pvbatch_test(ParaView.NRoSy test_pv_nrosy.py)
tensorscope_add_pvbatch_test(ParaView.NRoSyDesign test_pv_nrosy_design.py)
tensorscope_add_pvbatch_test(ParaView.NRoSySurfaceLICMapper test_pv_nrosy_surface_lic_mapper.py LABELS rendering)
